// open-in-difference: a ball inside an open tube, the two a union under a difference.  The
// kernel merges a union below the top level, so the ball, inside the tube's volume, is
// swallowed; POV-Ray's union keeps each solid's surfaces and shows it through the open top.
// A known difference (docs/pov.md): tests/pov/cli.sh uses it to check compare's thresholds
// and exit status 1; it is not part of the bit-identical suite.
camera(eye = [0, -6, 9], center = [0, 0, 0], fov = 40);
light(position = [2, -4, 12]);
background([0.1, 0.1, 0.2]);
difference() {
    union() {
        material(color = [0.8, 0.6, 0.3]) cylinder(h = 2, r = 1, center = true, open = true);
        material(color = [0.3, 0.6, 0.9]) sphere(0.5);
    }
    translate([3, 0, 0]) cube(0.5, center = true);
}
