// cylcone: a cylinder, a frustum and a cone (OpenSCAD's cylinder with r1, r2).
camera(eye = [3, -10, 6], center = [0, 0, 1.2], up = [0, 0, 1], fov = 32);
light(position = [-6, -8, 10]);
background([0.3, 0.3, 0.3]);
translate([-2, 0, 0]) material(color = [0.2, 0.6, 0.8]) cylinder(h = 3, r = 1);
translate([0.5, 0.5, 0]) material(color = [0.8, 0.3, 0.6]) cylinder(h = 2.5, r1 = 1.2, r2 = 0.4);
translate([2.6, -0.6, 0.2]) rotate([0, 20, 0]) material(color = [0.9, 0.8, 0.3])
    cylinder(h = 2, r1 = 0.8, r2 = 0);
