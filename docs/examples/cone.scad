cone(h = 4, r = 2);                            // apex at z = 4
translate([6, 0, 0]) cone(h = 4, r1 = 2, r2 = 1, center = true);   // a frustum
translate([12, 0, 0]) cone(h = 3, d = 2);
