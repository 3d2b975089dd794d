// light-shadowless: a shadowless light (diffuse only: no shadow, no highlight) with a
// shadow-casting one, on shiny solids.
camera(eye = [5, -8, 5], center = [0, 0, 0.7], fov = 38);
light(position = [-3, -4, 8], shadowless = true);
light(position = [5, 2, 6], color = [0.5, 0.5, 0.5]);
background([0.1, 0.1, 0.1]);
material(color = [0.7, 0.7, 0.7]) plane(n = [0, 0, 1], d = 0);
translate([0, 0, 0.8]) material(color = [0.3, 0.5, 0.9], phong = 0.9, specular = 0.5) sphere(0.8);
translate([1.8, 0, 0]) material(color = [0.9, 0.6, 0.2], phong = 0.6) cylinder(h = 1.5, r = 0.4);
