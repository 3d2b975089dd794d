// csg-cut-cut: a subtraction of a subtraction: A - (B - C); C's surface bounds the result
// with its inside in, so the scheme gives it the face colour, B's the cut colour.
camera(eye = [8, -10, 8], center = [0, 0, 0], fov = 30);
light(position = [10, -12, 20]);
difference() {
    cube(4, center = true);
    difference() {
        translate([1, -1, 1]) sphere(2);
        translate([1, -1, 1]) sphere(1.2);
    }
}
