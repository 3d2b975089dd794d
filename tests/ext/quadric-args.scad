// quadric-args.scad - quadric()'s ten coefficients as one vector in first place (as
// cube([x, y, z]) takes its size), and each argument that is not a number warned about at
// its place: the misreading these catch is quadric([...]) taken as a = [...], silently 0.
// expect-warning: 14:9: quadric([...]) expects a vector of 10 numbers
// expect-warning: 14:1: quadric() with every coefficient but J zero is not a surface
// expect-warning: 15:12: quadric(b=...) expects a number; using 0
// expect-warning: 15:21: quadric(c=...) expects a number; using 0
// expect-echo: true, false
module probe() echo(inside([0, 1.9, 0]), inside([0, 2.1, 0]));
// the ellipsoid of semi-axes [1, 2, 3] as one vector (read as a = [...], every coefficient
// 0, it would hold every point)
probe() quadric([1, 1 / 4, 1 / 9, 0, 0, 0, 0, 0, 0, -1]);
quadric(a = undef, b = 1, j = -1);  // undef is 0, without a warning
quadric([1, 2]);
quadric(1, "b", c = true, j = -1);
