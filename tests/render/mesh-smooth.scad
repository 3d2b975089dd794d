// mesh-smooth: the octahedron with given vertex normals (each the corner's direction from the
// centre), interpolated across the faces as POV-Ray's smooth triangles do, beside the same
// mesh read from STL with a crease angle that keeps its 109-degree edges sharp.
camera(eye = [4, -5, 3.5], center = [0, 0, 0], up = [0, 0, 1], fov = 35);
light(position = [6, -3, 8]);
background([0.15, 0.15, 0.2]);
P = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
material(color = [0.9, 0.6, 0.2], phong = 0.6)
    translate([-1.2, 0, 0])
        polyhedron(points = P, normals = P,
                   faces = [[0, 4, 2], [0, 2, 5], [0, 3, 4], [0, 5, 3],
                            [1, 2, 4], [1, 5, 2], [1, 4, 3], [1, 3, 5]]);
material(color = [0.3, 0.7, 0.9]) translate([1.2, 0, 0]) import("mesh/octahedron.stl", crease_angle = 60);
