// csg-nested: every operation nested five levels deep: difference of an intersection of a
// union of a difference..., with colours at several levels.
camera(eye = [6, -8, 6], center = [0, 0, 0], fov = 35);
light(position = [5, -7, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.6, 0.3]) difference() {
    intersection() {
        union() {
            difference() {
                cube(2.4, center = true);
                intersection() {
                    sphere(1.5);
                    material(color = [0.3, 0.5, 0.9]) cube([3, 3, 0.8], center = true);
                }
            }
            material(color = [0.9, 0.3, 0.3]) sphere(0.9);
        }
        sphere(1.65);
    }
    translate([1, -1, 1]) sphere(0.7);
    union() {
        cylinder(h = 4, r = 0.3, center = true);
        rotate([90, 0, 0]) cylinder(h = 4, r = 0.3, center = true);
    }
}
