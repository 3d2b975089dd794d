// box-edges: rays exactly through box edges.  At this odd size the centre column passes
// through the look-at point, on an edge of the first cube; POV-Ray's bounding tree (three or
// more objects and lights) tests a box's own single-precision bounds first, which misses
// some of those rays, and its camera rays are rounded as qcsg must round them.
// compare: -W 81 -H 61
camera(eye = [6, -8, 5], center = [0, 0, 0.5], fov = 35);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) cube([2, 1, 1.5]);
translate([-2, 1, 0]) material(color = [0.2, 0.6, 0.8]) cube(1.2, center = true);
material(color = [0.5, 0.8, 0.3]) difference() {
    translate([0, -3, 0]) cube([1, 1, 3]);
    translate([0.5, -2.5, 2]) sphere(0.4);
}
