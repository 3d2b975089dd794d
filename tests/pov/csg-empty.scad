// csg-empty: parts the kernel drops (zero sizes, a zero scale, a % subtree, an empty
// intersection operand) are left out of the export too; the rest renders as usual.
camera(eye = [4, -7, 4], center = [0, 0, 0.5], fov = 35);
light(position = [5, -5, 9]);
background([0.3, 0.3, 0.3]);
material(color = [0.8, 0.4, 0.2]) union() {
    cube([1, 1, 1]);
    cube([0, 1, 1]);
    scale([1, 0, 1]) sphere(1);
    %translate([2, 0, 0]) sphere(1);
    translate([-1.5, 0, 0]) sphere(0.6);
}
material(color = [0.2, 0.4, 0.8]) translate([0, 2, 0]) difference() {
    cube(1.4, center = true);
    sphere(0);
    cylinder(h = 3, r = 0.4, center = true);
}
intersection() {
    sphere(1);
    cube(0);
}
