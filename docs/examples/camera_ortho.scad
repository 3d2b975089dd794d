camera(eye = [0, -50, 0], center = [0, 0, 0], projection = "orthographic", height = 12);
sphere(5);
