// Bad mesh arguments warn and fall back: flat shading, the even-odd rule.
// expect-warning: 8:45: normals must be a list of 4 non-zero [x, y, z] vectors, one per point: shading the mesh flat
// expect-warning: 9:50: crease_angle must be a number of degrees above 0 and at most 180: shading the mesh flat
// expect-warning: 10:53: polygon3d(rule = ...) is "evenodd" or "nonzero": using "evenodd"
// expect-warning: 11:1: Point index 5 is out of bounds
P = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]];
F = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]];
polyhedron(points = P, faces = F, normals = [[0, 0, 1]]);
polyhedron(points = P, faces = F, crease_angle = 200);
polygon3d([[0, 0, 0], [1, 0, 0], [0, 1, 0]], rule = "winding");
polygon3d([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 5]]);
echo("done");
