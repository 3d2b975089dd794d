// ortho: an orthographic camera 6 units high on an intersection of three cylinders.
camera(eye = [6, -7, 5], center = [0, 0, 0], up = [0, 0, 1], projection = "orthographic", height = 3.5);
light(position = [5, -8, 9]);
background([0.9, 0.9, 0.85]);
material(color = [0.4, 0.5, 0.9], phong = 0.4)
    intersection() {
        cylinder(h = 4, r = 1, center = true);
        rotate([90, 0, 0]) cylinder(h = 4, r = 1, center = true);
        rotate([0, 90, 0]) cylinder(h = 4, r = 1, center = true);
    }
