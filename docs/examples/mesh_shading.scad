// An icosahedron shaded smooth: normals averaged over faces within 45 degrees
// (neighbouring faces of an icosahedron meet at 41.8).
t = (1 + sqrt(5)) / 2;
P = [[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
     [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]];
F = [[0, 5, 11], [0, 1, 5], [0, 7, 1], [0, 10, 7], [0, 11, 10], [1, 9, 5], [5, 4, 11],
     [11, 2, 10], [10, 6, 7], [7, 8, 1], [3, 4, 9], [3, 2, 4], [3, 6, 2], [3, 8, 6],
     [3, 9, 8], [4, 5, 9], [2, 11, 4], [6, 10, 2], [8, 7, 6], [9, 1, 8]];
polyhedron(P, F, crease_angle = 45);
// or one normal per point, interpolated across each face
translate([4, 0, 0]) polyhedron(P, F, normals = P);
