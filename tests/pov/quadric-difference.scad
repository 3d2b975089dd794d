// quadric-difference: quadrics on both sides of a difference: an infinite cylinder quadric
// as the base (a direct operand, written inverted) minus slabs, and a cone quadric as a
// cutter of a box; nested one level deeper in a union with a sphere.
camera(eye = [7, -9, 6], center = [0, 0, 0], fov = 38);
light(position = [6, -7, 11]);
background([0.2, 0.2, 0.2]);
material(color = [0.9, 0.6, 0.3]) difference() {
    quadric(coef = [1, 1, 0, 0, 0, 0, 0, 0, 0, -0.8]);
    translate([0, 0, 2]) cube([4, 4, 2], center = true);
    translate([0, 0, -2]) cube([4, 4, 2], center = true);
    cube([4, 0.4, 0.4], center = true);
}
translate([3, 0, 0]) material(color = [0.3, 0.6, 0.9]) union() {
    difference() {
        cube(2, center = true);
        quadric(coef = [1, 1, -1, 0, 0, 0, 0, 0, 0, 0]);
    }
    translate([0, 0, 1.3]) sphere(0.4);
}
