// declare-boxes: a module of boxes under transforms of their own (a rotation, a move), used
// twice under a rotation and a move, with the look-at on an edge: POV-Ray would compose each
// box's transform with a #declare's use otherwise than the renderer rounds the one world
// matrix it inverts, so the exporter writes such a subtree out at every use (declaring only
// its bare boxes, which compose exactly).  With the declaration, 3 pixels differed at 81x61
// (8 at 401x301).
// compare: -W 81 -H 61
camera(eye = [6, -8, 5], center = [0, 0, 0.5], fov = 35);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
module b() material(color = [0.8, 0.5, 0.2]) difference() {
    rotate([0, 0, 17]) cube([2, 1, 1.5]);
    translate([1, -1, 1]) rotate([0, 0, 40]) cube(1);
}
rotate([0, 0, 13]) b();
rotate([10, 0, 30]) translate([-3, 2, 0]) b();
