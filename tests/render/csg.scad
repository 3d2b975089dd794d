// csg: the CSG logo, difference(){intersection(){cube; sphere}; three axis cylinders}, the
// part painted as a whole and one cutter painted on its own (its cut faces take its colour).
camera(eye = [4, -5, 3.5], center = [0, 0, 0], up = [0, 0, 1], fov = 30);
light(position = [6, -3, 8]);
background([0.15, 0.15, 0.2]);
material(color = [0.9, 0.6, 0.2])
    difference() {
        intersection() {
            cube(2, center = true);
            sphere(1.3);
        }
        cylinder(h = 3, r = 0.6, center = true);
        rotate([90, 0, 0]) cylinder(h = 3, r = 0.6, center = true);
        rotate([0, 90, 0]) material(color = [0.3, 0.8, 0.4]) cylinder(h = 3, r = 0.6, center = true);
    }
