// box: a rotated cube with a phong highlight.
camera(eye = [7, -8, 6], center = [0, 0, 0], up = [0, 0, 1], fov = 30);
light(position = [10, -4, 12]);
background([0.2, 0.2, 0.25]);
rotate([10, 20, 30]) material(color = [0.8, 0.6, 0.2], phong = 0.6, phong_size = 30)
    cube([3, 2, 1.5], center = true);
