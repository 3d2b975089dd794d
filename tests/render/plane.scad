// plane: a sphere casting its shadow on an infinite floor (a half-space) to the horizon.
camera(eye = [1, -12, 3], center = [0, 0, 1], up = [0, 0, 1], fov = 40);
light(position = [-5, -3, 9]);
background([0.5, 0.6, 0.8]);
material(color = [0.7, 0.7, 0.6]) plane(n = [0, 0, 1], d = 0);
translate([0, 0, 1.2]) material(color = [0.8, 0.2, 0.2]) sphere(1);
