// logo: the CSG logo of examples/ with the default view and lights: the cube and sphere
// intersected, minus three axis cylinders.
difference() {
    intersection() {
        cube(15, center = true);
        sphere(10);
    }
    cylinder(h = 20, r = 5, center = true);
    rotate([90, 0, 0]) cylinder(h = 20, r = 5, center = true);
    rotate([0, 90, 0]) cylinder(h = 20, r = 5, center = true);
}
