// finish-phong: phong highlights of several sizes, one past POV-Ray's phong_size 60 cut.
camera(eye = [0, -10, 4], center = [0, 0, 0], fov = 35);
light(position = [-4, -8, 9]);
background([0.1, 0.1, 0.15]);
translate([-3, 0, 0]) material(color = [0.8, 0.2, 0.2], phong = 1, phong_size = 5) sphere(0.9);
translate([-1, 0, 0]) material(color = [0.2, 0.8, 0.2], phong = 0.7) sphere(0.9);
translate([1, 0, 0]) material(color = [0.2, 0.2, 0.8], phong = 1, phong_size = 60) sphere(0.9);
translate([3, 0, 0]) material(color = [0.8, 0.8, 0.2], phong = 0.5, phong_size = 200) sphere(0.9);
