// prim-cylinder: cylinders along +Z, centred and not, by radius and by diameter.
camera(eye = [5, -9, 6], center = [0, 0, 0.8], fov = 35);
light(position = [6, -5, 9]);
background([0.3, 0.3, 0.3]);
material(color = [0.8, 0.8, 0.3]) cylinder(h = 2, r = 0.8);
translate([2, 0.5, 0]) material(color = [0.3, 0.8, 0.8]) cylinder(h = 3, d = 1, center = true);
translate([-2, 0, 0]) rotate([90, 0, 0]) material(color = [0.8, 0.3, 0.8]) cylinder(h = 2, r = 0.6, center = true);
