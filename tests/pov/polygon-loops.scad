// polygon-loops: polygon3d loops POV-Ray's parser would read otherwise - a loop closed by
// hand (its first point repeated at the end), one that comes back to its first point halfway,
// one traced twice (empty by the even-odd rule) - and moved copies under a scale and a
// mirror.  The export splits a loop where it returns to its first point, which leaves the
// filling as it was and POV-Ray's reading the same; qcsg tests the polygon in POV-Ray's frame
// of those points.
// compare: -W 81 -H 61
camera(eye = [4, -9, 5], center = [1.5, 0, 1.5], up = [0, 0, 1], fov = 40);
light(position = [2, -6, 8]);
background([0.85, 0.9, 1]);
material(color = [0.8, 0.2, 0.2])
    polygon3d(points = [[0, 0, 0], [3, 0, 0], [3, 0, 3], [0, 0, 3],
                        [0.8, 0, 0.8], [2.2, 0, 0.8], [1.5, 0, 2.2]],
              paths = [[4, 5, 6, 4], [0, 1, 2, 3]]);
material(color = [0.2, 0.6, 0.3])
    polygon3d(points = [[3.2, 0, 0], [4.5, 0, 0], [3.85, 0, 0.8], [4.5, 0, 1.6], [3.2, 0, 1.6]],
              paths = [[0, 1, 2, 0, 2, 3, 4]]);
material(color = [0.9, 0.9, 0.2])
    polygon3d(points = [[-1, 0, 2], [0, 0, 2], [0, 0, 3], [-1, 0, 3]],
              paths = [[0, 1, 2, 3, 0, 1, 2, 3]]);
material(color = [0.3, 0.3, 0.8]) scale(2)
    polygon3d([[1.5, 0, -0.75], [2.5, 0, -0.1], [1.5, 0, -0.1]]);
material(color = [0.6, 0.3, 0.7]) translate([0, 1, 0]) mirror([1, 0, 0])
    polygon3d([[0, 0, 3.2], [1, 0, 3.2], [0, 0, 4]]);
