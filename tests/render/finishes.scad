// finishes: phong and phong_size, specular and roughness, metallic highlights, brilliance
// with ambient and diffuse.
camera(eye = [0, -10, 4], center = [0, 0, 0], up = [0, 0, 1], fov = 35);
light(position = [-4, -8, 9]);
light(position = [6, -4, 2], color = [0.4, 0.4, 0.4]);
background([0.2, 0.25, 0.2]);
translate([-3, 0, 0]) material(color = [0.8, 0.2, 0.2], phong = 1, phong_size = 80) sphere(0.9);
translate([-1, 0, 0]) material(color = [0.2, 0.8, 0.2], specular = 0.7, roughness = 0.01) sphere(0.9);
translate([1, 0, 0]) material(color = [0.9, 0.7, 0.1], phong = 0.9, phong_size = 20,
                              specular = 0.4, metallic = 1) sphere(0.9);
translate([3, 0, 0]) material(color = [0.3, 0.4, 0.9], ambient = 0.25, diffuse = 0.8,
                              brilliance = 3) sphere(0.9);
