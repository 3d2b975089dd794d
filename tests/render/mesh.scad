// mesh: an imported octahedron (binary STL) minus a sphere, beside a square pyramid written
// as a polyhedron (quad base, OpenSCAD's winding) and unioned with a cylinder: closed meshes
// as CSG solids with quadrics, flat-shaded.
camera(eye = [4, -5, 3.5], center = [0, 0, 0], up = [0, 0, 1], fov = 35);
light(position = [6, -3, 8]);
background([0.15, 0.15, 0.2]);
material(color = [0.9, 0.6, 0.2]) difference() {
    translate([-1.2, 0, 0]) import("mesh/octahedron.stl");
    translate([-1.2, -0.6, 0.6]) sphere(0.6);
}
material(color = [0.3, 0.7, 0.9]) union() {
    polyhedron(points = [[0.5, -0.75, -0.75], [2, -0.75, -0.75], [2, 0.75, -0.75],
                         [0.5, 0.75, -0.75], [1.25, 0, 0.75]],
               faces = [[0, 1, 2, 3], [4, 1, 0], [4, 2, 1], [4, 3, 2], [4, 0, 3]]);
    translate([1.25, 0, -1]) cylinder(h = 0.5, r = 0.5);
}
