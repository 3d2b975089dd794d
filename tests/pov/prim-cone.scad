// prim-cone: cone() with its apex up and down, and a frustum.
camera(eye = [4, -10, 4], center = [0, 0, 1], fov = 35);
light(position = [-5, -8, 10]);
background([0.25, 0.3, 0.25]);
material(color = [0.9, 0.6, 0.1]) cone(h = 2.5, r = 1);
translate([2.4, 0, 0]) material(color = [0.2, 0.5, 0.9]) cone(h = 2, r1 = 0.3, r2 = 1.1);
translate([-2.4, 0, 0]) material(color = [0.7, 0.2, 0.5]) cylinder(h = 2, r1 = 1, r2 = 0.5);
