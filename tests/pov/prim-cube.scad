// prim-cube: cube() at the origin and centred, non-cubic sizes, under a point light.
camera(eye = [6, -8, 5], center = [0, 0, 0.5], fov = 35);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) cube([2, 1, 1.5]);
translate([-2, 1, 0]) material(color = [0.2, 0.6, 0.8]) cube(1.2, center = true);
