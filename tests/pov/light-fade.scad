// light-fade: point lights with fade_distance and fade_power 1 and 2 over a long floor.
camera(eye = [0, -12, 5], center = [0, 2, 0], fov = 45);
light(position = [-3, 0, 2], color = [1, 0.8, 0.6], fade_distance = 2, fade_power = 2);
light(position = [3, 3, 1.5], color = [0.6, 0.8, 1], fade_distance = 3, fade_power = 1);
background([0.02, 0.02, 0.05]);
material(color = [0.8, 0.8, 0.8]) plane(n = [0, 0, 1], d = 0);
for (i = [-2 : 2]) translate([i * 1.6, 2, 0.5]) material(color = [0.8, 0.5, 0.3], specular = 0.4) sphere(0.5);
