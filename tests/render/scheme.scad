// scheme: a scene with a light but no colours: faces in OpenSCAD's Cornfield #f9d72c, the
// faces cut by the subtracted sphere in #9dcb51, the background #ffffe5.
camera(eye = [12, -15, 10], center = [0, 0, 0], up = [0, 0, 1], fov = 30);
light(position = [10, -20, 30]);
difference() {
    cube(8, center = true);
    translate([2, -2, 2]) sphere(4);
}
