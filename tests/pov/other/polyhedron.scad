// polyhedron: closed meshes exported as mesh2 with inside_vector (so they are solids in
// CSG): a tetrahedron, a cube of quads minus a sphere, and an L-shaped prism whose
// non-convex ends are ear-clipped into triangles.  Checked by POV-Ray parsing and rendering
// it without a warning, and by a bit-identical comparison (tests/pov/cli.sh).
camera(eye = [30, -40, 30], center = [5, 5, 5], fov = 35);
light(position = [30, -30, 50]);
background([0.2, 0.2, 0.25]);
material(color = [0.9, 0.6, 0.3])
    polyhedron(points = [[0, 0, 0], [10, 0, 0], [0, 10, 0], [0, 0, 10]],
               faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]);
translate([12, 0, 0]) material(color = [0.3, 0.6, 0.9]) difference() {
    polyhedron(points = [[0, 0, 0], [8, 0, 0], [8, 8, 0], [0, 8, 0],
                         [0, 0, 8], [8, 0, 8], [8, 8, 8], [0, 8, 8]],
               faces = [[0, 1, 2, 3], [4, 5, 1, 0], [7, 6, 5, 4],
                        [5, 6, 2, 1], [6, 7, 3, 2], [7, 4, 0, 3]]);
    translate([8, 0, 8]) sphere(4);
}
translate([0, 12, 0]) material(color = [0.5, 0.8, 0.4])
    polyhedron(points = [[6, 3, 0], [3, 3, 0], [3, 6, 0], [0, 6, 0], [0, 0, 0], [6, 0, 0],
                         [6, 3, 4], [3, 3, 4], [3, 6, 4], [0, 6, 4], [0, 0, 4], [6, 0, 4]],
               faces = [[0, 1, 2, 3, 4, 5], [11, 10, 9, 8, 7, 6],
                        [0, 6, 7, 1], [1, 7, 8, 2], [2, 8, 9, 3], [3, 9, 10, 4],
                        [4, 10, 11, 5], [5, 11, 6, 0]]);
