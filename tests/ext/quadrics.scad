// quadrics.scad - qcsg's quadric extensions evaluate, with their defaults, into the tree.
// expect-echo: "quadrics"
echo("quadrics");
ellipsoid([1, 2, 3]);
cone(h = 2, r1 = 1);
cylinder(h = 3, r = 1, open = true);
paraboloid(r = 2, h = 4);
hyperboloid(r = 1, c = 2, h = 4, sheets = 2);
plane([0, 0, 1], 2);
quadric(coef = [1, 1, -1, 0, 0, 0, 0, 0, 0, -1]);
