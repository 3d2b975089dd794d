camera(eye = [20, -30, 15], center = [0, 0, 2], up = [0, 0, 1], fov = 30);
cube(4, center = true);
