// light-point-shadow: hard shadows from two point lights of different colours on a floor
// and on each other.
camera(eye = [5, -9, 6], center = [0, 0, 0.8], fov = 38);
light(position = [4, -3, 8], color = [1, 0.9, 0.8]);
light(position = [-5, -4, 5], color = [0.3, 0.4, 0.6]);
background([0.05, 0.05, 0.1]);
material(color = [0.7, 0.7, 0.7]) translate([0, 0, -0.25]) cube([8, 8, 0.5], center = true);
translate([0, 0, 1]) material(color = [0.9, 0.3, 0.2]) sphere(0.8);
translate([1.5, 1, 0]) material(color = [0.3, 0.6, 0.9]) cylinder(h = 2.2, r = 0.4);
translate([-1.5, 0.5, 0]) material(color = [0.9, 0.8, 0.3]) cone(h = 1.6, r = 0.7);
