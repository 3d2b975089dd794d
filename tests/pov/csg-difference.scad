// csg-difference: a block minus three cutters that overshoot; cut faces take the cutter's
// colour where it has one, the block's otherwise.
camera(eye = [6, -7, 5], center = [0, 0, 0], fov = 35);
light(position = [7, -5, 9]);
background([0.15, 0.15, 0.2]);
material(color = [0.85, 0.75, 0.5]) difference() {
    cube([3, 2, 1.6], center = true);
    translate([-0.8, 0, 0]) sphere(0.8);
    material(color = [0.2, 0.6, 0.9]) translate([0.8, 0, 0]) cylinder(h = 3, r = 0.5, center = true);
    translate([0, 0, 0.8]) rotate([0, 45, 0]) cube(0.8, center = true);
}
