// unbounded-clipped: unbounded quadrics clipped by CSG: an infinite paraboloid in a cube,
// an infinite two-sheet hyperboloid in a sphere, a cone quadric minus a slab.
camera(eye = [8, -10, 6], center = [0, 0, 0.5], fov = 38);
light(position = [6, -9, 14]);
background([0.25, 0.2, 0.2]);
material(color = [0.5, 0.9, 0.4]) intersection() {
    paraboloid(r = 1, h = 1, bounded = false);
    translate([0, 0, 1]) cube([3, 3, 2], center = true);
}
translate([3, 0, 0]) material(color = [0.9, 0.4, 0.3]) intersection() {
    sphere(1.5);
    hyperboloid(r = 0.5, c = 0.5, sheets = 2, bounded = false);
}
translate([-3, 0, 0]) material(color = [0.4, 0.5, 0.9]) difference() {
    intersection() {
        quadric(coef = [1, 1, -0.5, 0, 0, 0, 0, 0, 0, 0]);
        cube([3, 3, 3], center = true);
    }
    cube([4, 4, 0.4], center = true);
}
