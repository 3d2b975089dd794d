// camera-ortho: an orthographic camera with an explicit view height, looking down a
// diagonal at a union.
camera(eye = [6, -7, 5], center = [0, 0, 0], projection = "orthographic", height = 4);
light(position = [5, -8, 9]);
background([0.9, 0.9, 0.85]);
material(color = [0.4, 0.5, 0.9], phong = 0.4) union() {
    cube(1.5, center = true);
    sphere(1);
    translate([0, 0, 0.75]) cone(h = 1, r = 0.6);
}
