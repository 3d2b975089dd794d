// polygon-edges: rays exactly along polygon edges.  At this odd size the centre column runs
// through the look-at point (3, 0, 1.5), down the edges at x = 3 of a square with a hole, of a
// moved copy and of a triangle's side, all in the plane y = 0: POV-Ray counts a point on an
// edge in, in its own frame of the polygon, and qcsg must decide those rays as it does.
// compare: -W 81 -H 61
camera(eye = [4, -9, 5], center = [3, 0, 1.5], up = [0, 0, 1], fov = 40);
light(position = [2, -6, 8]);
background([0.85, 0.9, 1]);
material(color = [0.8, 0.2, 0.2])
    polygon3d(points = [[0, 0, 0], [3, 0, 0], [3, 0, 3], [0, 0, 3],
                        [0.8, 0, 0.8], [2.2, 0, 0.8], [1.5, 0, 2.2]],
              paths = [[0, 1, 2, 3], [4, 5, 6]]);
material(color = [0.2, 0.6, 0.3]) translate([3, 0, 3.2])
    polygon3d([[0, 0, 0], [1.5, 0, 0], [1.5, 0, 1], [0, 0, 1]]);
material(color = [0.3, 0.3, 0.8])
    polygon3d([[3, 0, -1.5], [5, 0, -0.2], [3, 0, -0.2]]);
