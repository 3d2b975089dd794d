// spheres: three spheres on a point light, one shadowing another; background colour.
camera(eye = [6, -9, 5], center = [0, 0, 0.5], up = [0, 0, 1], fov = 35);
light(position = [8, -6, 12], color = [1, 1, 1]);
background([0.1, 0.15, 0.3]);
material(color = [0.9, 0.3, 0.2]) sphere(1.2);
translate([2.2, 0.8, 0.4]) material(color = [0.2, 0.7, 0.3]) sphere(0.8);
translate([1.6, -1.4, 2.6]) material(color = [0.3, 0.4, 0.9]) sphere(0.5);
