// light-parallel: directional lights (POV-Ray's parallel, placed beyond its reach) casting
// parallel shadows, one low and coloured.
camera(eye = [6, -9, 6], center = [0, 0, 0.5], fov = 36);
light(direction = [0.4, -0.6, 1]);
light(direction = [-1, -0.2, 0.3], color = [0.3, 0.25, 0.2]);
background([0.3, 0.35, 0.45]);
material(color = [0.6, 0.6, 0.55]) plane(n = [0, 0, 1], d = 0);
translate([0, 0, 1]) material(color = [0.8, 0.3, 0.3]) sphere(1);
translate([2, 1.5, 0]) material(color = [0.3, 0.7, 0.4]) cube([0.8, 0.8, 2]);
