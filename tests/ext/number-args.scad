// number-args.scad - quadric()'s ten coefficients as one vector in first place (as
// cube([x, y, z]) takes its size), and each number argument of qcsg's own solids that is
// not a number warned about at its place: the misreading these catch is quadric([...])
// taken as a = [...], silently 0, and a paraboloid(r = [1, 2]) silently of radius 1.
// expect-echo: true, false
// expect-warning: 22:9: quadric([...]) expects a vector of 10 numbers
// expect-warning: 22:1: quadric() with every coefficient but J zero is not a surface
// expect-warning: 23:12: quadric(b=...) expects a number; using 0
// expect-warning: 23:21: quadric(c=...) expects a number; using 0
// expect-warning: 24:16: paraboloid(r=...) expects a number; using 1
// expect-warning: 25:17: hyperboloid(r=...) expects a number; using 1
// expect-warning: 25:46: hyperboloid(sheets=...) expects a number; using 1
// expect-warning: 26:18: plane(d=...) expects a number; using 0
module probe() echo(inside([0, 1.9, 0]), inside([0, 2.1, 0]));
// the ellipsoid of semi-axes [1, 2, 3] as one vector (read as a = [...], every coefficient
// 0, it would hold every point)
probe() quadric([1, 1 / 4, 1 / 9, 0, 0, 0, 0, 0, 0, -1]);
// undef is the default, without a warning
quadric(a = undef, b = 1, j = -1);
paraboloid(r = undef);
// each of these warns
quadric([1, 2]);
quadric(1, "b", c = true, j = -1);
paraboloid(r = [1, 2], h = 1);
hyperboloid(r = true, c = 1, h = 2, sheets = "two");
plane([0, 0, 1], "d");
