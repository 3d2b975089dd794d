// declare-shared: one module instantiated many times (a grid and a mirrored copy): the
// exporter writes it once with #declare and uses it with one transform each.  (A box under a
// transform of its own inside it would be written out at every use instead, as POV-Ray
// composes such a box's transforms otherwise than the renderer: tests/pov/declare-boxes.scad.)
camera(eye = [10, -14, 12], center = [0, 0, 0], fov = 35);
light(position = [10, -8, 20]);
background([0.2, 0.2, 0.25]);
module bolt() {
    material(color = [0.7, 0.7, 0.75], phong = 0.5) difference() {
        union() {
            cylinder(h = 0.6, r = 0.7);
            cylinder(h = 2, r = 0.35);
        }
        translate([0, 0, 0.45]) scale([1, 0.2, 0.4]) sphere(0.5);
    }
}
for (x = [-2 : 2], y = [-1 : 1]) translate([x * 2, y * 2, 0]) bolt();
mirror([0, 0, 1]) translate([0, 4, 0]) bolt();
