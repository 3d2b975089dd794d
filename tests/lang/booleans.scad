// booleans.scad - union, difference and intersection (reference section 17): nesting,
// empty ones, loops inside, render(convexity), and that OpenSCAD does not even evaluate the
// arguments of the boolean operations (no warnings, no echo).
union(echo("u-arg") 1) cube();
intersection(1, 2, a = 3) cube();
difference(x = nosuch) cube();
group(5) cube();
union() { cube(1); sphere(1); }
difference() { cube(10, center = true); sphere(6); cylinder(h = 20, r = 2, center = true); }
intersection() { cube(10, center = true); sphere(7); }
union();
difference() cube();
intersection() { }
union() { union() { cube(); } }
difference() { for (i = [0:1]) translate([i, 0, 0]) cube(); sphere(); }
translate([1, 2, 3]) rotate([0, 90, 0]) scale(2) cube();
render() difference() { cube(2); sphere(1); }
render() cube();
render(5) cube();
render(convexity = "a") cube();
render(convexity = -3) cube();
render(convexity = 1e20) cube();
render(c = 1) cube();
union(5) cube();
difference(convexity = 3) cube();
intersection(1, 2) cube();
group() cube();
render(1, 2) cube();
