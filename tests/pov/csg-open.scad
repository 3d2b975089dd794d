// csg-open: open cylinders and cones in CSG: a block minus an open tube (the tube's caps
// bound the cut but are not drawn), an open cone intersected with a sphere.
camera(eye = [5, -7, 6], center = [0, 0, 0], fov = 38);
light(position = [5, -6, 10]);
background([0.25, 0.25, 0.3]);
material(color = [0.8, 0.7, 0.5]) difference() {
    cube([3, 3, 1], center = true);
    cylinder(h = 2, r = 0.8, center = true, open = true);
}
translate([0, 3, 0]) material(color = [0.4, 0.7, 0.8]) intersection() {
    sphere(1.2);
    cone(h = 3, r1 = 1.4, r2 = 0.2, center = true, open = true);
}
