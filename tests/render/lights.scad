// lights: a point light with fade, a shadowless fill light (diffuse only, no shadow, no
// highlight) and a directional light, on shiny solids over a floor.
camera(eye = [5, -9, 5], center = [0, 0, 0.8], up = [0, 0, 1], fov = 38);
light(position = [4, -5, 7], color = [0.9, 0.85, 0.7], fade_distance = 8, fade_power = 2);
light(position = [-6, -2, 3], color = [0.3, 0.3, 0.5], shadowless = true);
light(direction = [0.3, -1, 0.6], color = [0.4, 0.3, 0.2]);
background([0.05, 0.05, 0.1]);
material(color = [0.6, 0.6, 0.6]) translate([0, 0, -0.5]) cube([8, 8, 0.5], center = true);
translate([-1, 0, 0.8]) material(color = [0.9, 0.9, 0.9], phong = 0.8) sphere(0.8);
translate([1.3, 0.5, 0]) material(color = [0.4, 0.6, 0.9], specular = 0.5) cylinder(h = 1.8, r = 0.6);
