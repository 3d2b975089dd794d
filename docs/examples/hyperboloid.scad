hyperboloid(r = 1, c = 2, h = 6);              // one sheet: a cooling-tower waist
translate([6, 0, 0]) hyperboloid(r = 1, c = 1, h = 4, sheets = 2);  // two bowls
translate([12, 0, 0]) hyperboloid(r = 1, c = 2, h = 6, center = false);
