// mesh-knot.scad - an imported mesh combined with quadrics: a trefoil knot (a closed tube of
// 3456 triangles, mesh-knot.stl beside this file) shaded smooth, cut flat by a half-space,
// with a sphere threaded through its middle and a ring of cylinders.  The knot is a solid,
// so the cut shows its inside and the sphere and the knot merge where they meet.
camera(eye = [9, -11, 8], center = [0, 0, -0.3], up = [0, 0, 1], fov = 35);
light(position = [12, -8, 16]);
background([0.12, 0.13, 0.16]);
material(color = [0.85, 0.55, 0.2], phong = 0.5, phong_size = 40) intersection() {
    union() {
        import("mesh-knot.stl", crease_angle = 60);
        sphere(1.1);
    }
    plane(n = [0, 0, 1], d = 0.6);                 // keep everything below z = 0.6
}
material(color = [0.3, 0.5, 0.8])
    for (a = [0 : 60 : 359])
        rotate(a) translate([3.6, 0, -1.6]) cylinder(h = 0.5, r = 0.35);
