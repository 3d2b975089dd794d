cylinder(h = 6, r = 2, open = true);           // a tube: no end caps
translate([6, 0, 0]) cone(h = 4, r = 2, open = true);
