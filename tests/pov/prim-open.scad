// prim-open: open cylinders and cones (tubes without caps), seen from above so the insides
// show: the inner wall is lit two-sided, as POV-Ray's open shapes.
camera(eye = [3, -6, 7], center = [0, 0, 0.5], fov = 40);
light(position = [2, -3, 9]);
background([0.15, 0.15, 0.15]);
material(color = [0.8, 0.8, 0.8]) translate([0, 0, -0.1]) cube([8, 6, 0.1], center = true);
material(color = [0.9, 0.4, 0.2]) cylinder(h = 1.5, r = 1, open = true);
translate([2.3, 0, 0]) material(color = [0.2, 0.7, 0.4]) cone(h = 1.5, r1 = 1, r2 = 0.4, open = true);
