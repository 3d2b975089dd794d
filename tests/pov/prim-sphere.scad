// prim-sphere: spheres of several radii, one by its diameter, one cut in two by a cube.
camera(eye = [0, -9, 3], center = [0, 0, 0], fov = 40);
light(position = [-4, -6, 8]);
background([0.1, 0.1, 0.2]);
material(color = [0.9, 0.2, 0.2]) sphere(1);
translate([2.4, 0, 0]) material(color = [0.2, 0.9, 0.2]) sphere(d = 1.2);
translate([-2.6, 0, 0]) material(color = [0.3, 0.3, 0.9]) sphere(r = 1.3);
