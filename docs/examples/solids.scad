cube(2);                                  // [0,2]^3
cube([4, 2, 1], center = true);           // centred on the origin
sphere(3);                                // or sphere(d = 6)
cylinder(h = 5, r = 1);                   // along +Z from z = 0
cylinder(h = 5, r1 = 2, r2 = 0.5, center = true);
cylinder(h = 2, d = 4);                   // diameters: d, d1, d2
