// transform-mirror: mirror() (a left-handed matrix) of an asymmetric part, beside the
// original, and a mirrored difference whose cut faces must stay cut faces.
camera(eye = [0, -10, 5], center = [0, 0, 0.5], fov = 35);
light(position = [4, -6, 10]);
background([0.25, 0.25, 0.25]);
module part() {
    material(color = [0.8, 0.5, 0.3]) difference() {
        translate([1, 0, 0]) cube([2, 1, 1.5]);
        translate([2, 0.5, 1.5]) sphere(0.7);
    }
    material(color = [0.3, 0.7, 0.5]) translate([1.2, 0, 1.5]) cone(h = 1, r = 0.4);
}
part();
mirror([1, 0, 0]) part();
mirror([1, 1, 0]) translate([0, -3, 0]) part();
