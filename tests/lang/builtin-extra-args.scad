// Extra positional arguments of builtin modules: one warning per call, however many,
// in its place among the other argument warnings.
cube(1, 2, 3, 4);
sphere(1, 2, 3);
cylinder(1, 2, 3, 4, 5, 6);
multmatrix(1) cube(1);
cylinder(h=1, r=1, d=3);
cylinder(h=1, r2=1, d2=3);
cube(1, 2, foo = 1, 3, 4);
cube(1, 2, 3, 4, $fn = 3, bar = 2);
