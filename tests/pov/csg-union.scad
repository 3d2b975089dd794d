// csg-union: an explicit union of overlapping solids with their own colours, inside an
// implicit one (a module), lit from two sides.
camera(eye = [5, -7, 5], center = [0, 0, 0.5], fov = 38);
light(position = [6, -4, 9]);
light(position = [-6, -5, 4], color = [0.3, 0.3, 0.4]);
background([0.2, 0.2, 0.2]);
module part() {
    union() {
        material(color = [0.8, 0.3, 0.3]) cube([2, 2, 1], center = true);
        material(color = [0.3, 0.8, 0.3]) translate([0, 0, 0.5]) sphere(0.8);
        material(color = [0.3, 0.3, 0.8]) cylinder(h = 2, r = 0.3);
    }
}
part();
