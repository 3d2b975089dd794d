// polyhedron: meshes the kernel cannot trace yet, exported as mesh2 with inside_vector (so
// they are solids in CSG): a tetrahedron, a cube of quads split into triangles, and a
// polyhedron minus a sphere.  Checked by POV-Ray parsing and rendering it (tests/pov/cli.sh).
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
