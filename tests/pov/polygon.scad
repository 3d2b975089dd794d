// polygon: planar polygons in space as surfaces (polygon3d, POV-Ray's polygon) - a square
// with a triangular hole standing upright, a pentagram by the even-odd rule (its centre
// open), a tilted concave outline with a repeated point - casting shadows on a floor.
camera(eye = [4, -9, 5], center = [3, 0, 1.5], up = [0, 0, 1], fov = 40);
light(position = [2, -6, 8]);
background([0.85, 0.9, 1]);
material(color = [0.9, 0.9, 0.9]) translate([-2, -3, -0.01]) cube([11, 7, 0.01]);
material(color = [0.8, 0.2, 0.2])
    polygon3d(points = [[0, 0, 0], [3, 0, 0], [3, 0, 3], [0, 0, 3],
                        [0.8, 0, 0.8], [2.2, 0, 0.8], [1.5, 0, 2.2]],
              paths = [[0, 1, 2, 3], [4, 5, 6]]);
star = [for (i = [0 : 4]) [5 + 1.5 * cos(90 + 144 * i), 0, 1.8 + 1.5 * sin(90 + 144 * i)]];
material(color = [0.2, 0.6, 0.3]) polygon3d(star);
material(color = [0.3, 0.3, 0.8]) translate([6.5, 1, 0]) rotate([-30, 0, 20])
    polygon3d(points = [[0, 0, 0], [2, 0, 0], [2, 0, 2], [1, 0, 1], [1, 0, 1], [0, 0, 2]]);
