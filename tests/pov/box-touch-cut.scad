// box-touch-cut: box-touch-difference.scad's box under one difference, where the face the
// centre ray enters by shows at its touch.  The sphere cuts the ray behind the touch: the
// graze, an interval of no length, must survive the difference where no cutter meets it,
// as POV-Ray keeps a hit that lies inside none of the cutters.
// compare: -W 81 -H 61
camera(eye = [6.182, -6.379, 4.254], center = [0, 0, 0], fov = 51);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) difference() {
    rotate([-35, 45, -35]) translate([-0.5, 0, 0]) cube([1.78, 1.42, 1.79]);
    translate([-2.65, 1.74, 0]) rotate([-2, -44, -10]) cube([1.40, 1.84, 0.79], center = true);
    translate([-1.85, 1.91, -1.27]) sphere(0.4);
}
