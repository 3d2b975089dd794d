// default-scheme: a plain OpenSCAD script: no camera (OpenSCAD's default view framing the
// model), no lights (the default pair fixed to the camera), no colours (Cornfield faces,
// #9dcb51 cut faces, #ffffe5 background).
difference() {
    cube(10, center = true);
    sphere(6.5);
    cylinder(h = 12, r = 2, center = true);
}
