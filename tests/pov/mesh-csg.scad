// mesh-csg: closed meshes as CSG solids with quadrics, nested: an imported octahedron cut by
// a sphere, a polyhedron (a square pyramid) intersected with a cylinder, and a union of the
// two with a mirrored, non-uniformly scaled copy.  POV-Ray gets mesh2 with inside_vector.
camera(eye = [5, -7, 4.5], center = [0, 0, 0.3], up = [0, 0, 1], fov = 40);
light(position = [6, -4, 9]);
background([0.9, 0.9, 0.85]);
pyramid = [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0], [0, 0, 1.6]];
module pyr() polyhedron(points = pyramid,
                        faces = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [0, 3, 2, 1]]);
material(color = [0.8, 0.3, 0.2], phong = 0.5)
    translate([-1.4, 0, 0.2]) difference() {
        scale(1.3) import("mesh/octahedron.stl");
        translate([0.5, -0.5, 0.5]) sphere(0.8);
    }
material(color = [0.2, 0.5, 0.8])
    translate([1.4, 0, -0.6]) intersection() {
        pyr();
        cylinder(h = 3, r = 0.85, center = true);
    }
color("gold") translate([0, 1.8, -0.6]) union() {
    pyr();
    mirror([1, 0, 0]) scale([0.6, 1.4, 0.8]) translate([0.8, 0, 0]) pyr();
}
