// mesh-gem.scad - a polyhedron made by list comprehensions (an eight-sided gem: a crown, a
// girdle and a pavilion), then carved with quadrics: a spherical dish in its table and a
// cone drilled up its axis.  The polyhedron is closed, so it is a solid in every boolean.
camera(eye = [6, -8, 5], center = [0, 0, 0.2], up = [0, 0, 1], fov = 30);
light(position = [8, -5, 10]);
background([0.95, 0.95, 0.9]);
n = 8;
ring = function(r, z, a0) [for (i = [0 : n - 1]) [r * cos(a0 + 360 * i / n),
                                                  r * sin(a0 + 360 * i / n), z]];
points = concat(ring(1.2, 1, 22.5),                  // table, 0 .. n-1
                ring(2, 0.4, 0),                     // girdle top, n .. 2n-1
                ring(2, 0.2, 0),                     // girdle bottom, 2n .. 3n-1
                [[0, 0, -1.6]]);                     // culet, 3n
faces = concat(
    [[for (i = [n - 1 : -1 : 0]) i]],                // the table, clockwise seen from above
    [for (i = [0 : n - 1]) [i, (i + 1) % n, n + (i + 1) % n, n + i]],                // crown
    [for (i = [0 : n - 1]) [n + i, n + (i + 1) % n, 2 * n + (i + 1) % n, 2 * n + i]], // girdle
    [for (i = [0 : n - 1]) [2 * n + i, 2 * n + (i + 1) % n, 3 * n]]);              // pavilion
material(color = [0.2, 0.6, 0.55], phong = 0.8, phong_size = 60) difference() {
    polyhedron(points, faces);
    translate([0, 0, 2.7]) sphere(1.9);              // a dish in the table
    translate([0, 0, -2]) cylinder(h = 2.2, r1 = 0.45, r2 = 0);   // a cone up the axis
}
echo("a polyhedron of", len(points), "points and", len(faces), "faces, carved by quadrics");
