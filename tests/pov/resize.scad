// resize(): children scaled to a given size, with auto; the kernel's scale is exported.
camera(eye = [6, -8, 5], center = [0, 0, 1], fov = 35);
light(position = [5, -7, 10]);
background([0.2, 0.25, 0.3]);
material(color = [0.9, 0.5, 0.3]) resize([3, 1, 2]) sphere(1);
translate([0, 2.5, 0]) material(color = [0.3, 0.8, 0.5]) resize([2, 0, 0], auto = true) cylinder(h = 3, r = 0.5);
