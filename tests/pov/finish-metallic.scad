// finish-metallic: metallic tints of phong and specular highlights, at 0.5 and 1.
camera(eye = [0, -10, 4], center = [0, 0, 0], fov = 35);
light(position = [-4, -8, 9]);
light(position = [6, -3, 3], color = [0.5, 0.5, 0.5]);
background([0.2, 0.2, 0.2]);
translate([-2, 0, 0]) material(color = [0.9, 0.6, 0.1], phong = 0.9, phong_size = 30, metallic = 1) sphere(0.9);
translate([0, 0, 0]) material(color = [0.2, 0.5, 0.9], specular = 0.8, roughness = 0.02, metallic = 0.5) sphere(0.9);
translate([2, 0, 0]) material(color = "gold", diffuse = 0.7, phong = 0.9, phong_size = 60, metallic = 1) sphere(0.9);
