// finish-specular: specular with several roughnesses (roughness is 1/exponent).
camera(eye = [0, -10, 4], center = [0, 0, 0], fov = 35);
light(position = [4, -8, 9]);
background([0.15, 0.1, 0.1]);
translate([-3, 0, 0]) material(color = [0.6, 0.3, 0.3], specular = 1, roughness = 0.3) sphere(0.9);
translate([-1, 0, 0]) material(color = [0.3, 0.6, 0.3], specular = 0.6) sphere(0.9);
translate([1, 0, 0]) material(color = [0.3, 0.3, 0.6], specular = 0.9, roughness = 0.003) sphere(0.9);
translate([3, 0, 0]) material(color = [0.6, 0.6, 0.3], specular = 0.5, phong = 0.5, roughness = 0.02) sphere(0.9);
