// A square with a triangular hole, standing in the plane y = 0, and a pentagram whose
// centre the rule fills (nonzero) or leaves open (evenodd).
polygon3d(points = [[0, 0, 0], [4, 0, 0], [4, 0, 4], [0, 0, 4],
                    [1, 0, 1], [3, 0, 1], [2, 0, 3]],
          paths = [[0, 1, 2, 3], [4, 5, 6]]);
star = [for (i = [0 : 4]) [6 + 2 * cos(90 + 144 * i), 0, 2 + 2 * sin(90 + 144 * i)]];
polygon3d(star, rule = "nonzero");
translate([5, 0, 0]) polygon3d(star);
