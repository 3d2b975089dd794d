// box-touch-difference: the centre ray only touches an edge of a rotated box, the first
// operand of a difference inside another difference.  POV-Ray's difference and intersection
// pass on their operands' hits in reverse order, so of the two equal hits of a touch the
// face the ray leaves by shows under an even number of them (as at the top level), the face
// it enters by under an odd number (box-touch-cut.scad).
// compare: -W 81 -H 61
camera(eye = [6.182, -6.379, 4.254], center = [0, 0, 0], fov = 51);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) difference() {
    difference() {
        rotate([-35, 45, -35]) translate([-0.5, 0, 0]) cube([1.78, 1.42, 1.79]);
        translate([-2.65, 1.74, 0]) rotate([-2, -44, -10]) cube([1.40, 1.84, 0.79], center = true);
    }
    translate([3, 3, 3]) sphere(0.2);
}
