// deprecated-modules.scad - OpenSCAD 2021.01 still runs assign() (its values taken from the
// enclosing scope, not one another) and child(), each with its DEPRECATED note; resize()
// keeps its convexity in the tree as OpenSCAD casts it.
a = 5;
assign(a = 1, b = a) echo(a, b);
assign(c = 2) assign(d = c) { echo(c, d); cube(d); }
assign(3) echo("positional values are ignored");
module first() child(0);
module pick(i) child(i);
first() { sphere(2); cube(1); }
pick(1) { sphere(2); cube(1); }
first() sphere(3);
resize([1, 2, 3], convexity = 3) cube(1);
resize([1, 2, 3], false, 2.7) cube(1);
resize([1, 2, 3], convexity = -4) cube(1);
resize([1, 2, 3], convexity = 1e10) cube(1);
resize([1, 2, 3], convexity = "a") cube(1);
