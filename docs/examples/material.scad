material(color = "gold", diffuse = 0.7, phong = 0.9, phong_size = 60, metallic = 1)
    sphere(2);
translate([5, 0, 0]) material(color = [0.1, 0.2, 0.8], reflection = 0.3) cube(2);
material(specular = 0.5, roughness = 0.01) translate([-5, 0, 0]) color("red") cube(2);
