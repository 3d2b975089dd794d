// A tetrahedron: faces list point indices, clockwise seen from outside.
polyhedron(
    points = [[0, 0, 0], [10, 0, 0], [0, 10, 0], [0, 0, 10]],
    faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
