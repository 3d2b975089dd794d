// mesh-extensions.scad - qcsg's mesh arguments in the tree: polyhedron's normals and
// crease_angle, and polygon3d with its paths and rule.  The dump
// writes each back in qcsg's syntax, with OpenSCAD's own arguments first.
P = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]];
F = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]];
polyhedron(P, F, crease_angle = 40);
polyhedron(points = P, faces = F, normals = P - [[0.2, 0.2, 0.2], [0.2, 0.2, 0.2],
                                                 [0.2, 0.2, 0.2], [0.2, 0.2, 0.2]]);
polygon3d([[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 0], [1, 1, 0], [3, 1, 0], [2, 3, 0]],
          [[0, 1, 2, 3], [4, 5, 6]]);
polygon3d(points = [[0, 0, 1], [2, 0, 1], [1, 2, 1]], rule = "nonzero");
polygon3d([[0, 0], [1, 0], [0, 1]]);
