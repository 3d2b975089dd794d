// box-rotated-edges: boxes under matrices (rotations, a non-uniform scale, a mirror) with the
// first one's vertical edge on the look-at point, so that at this odd size the centre column
// runs exactly along it.  POV-Ray tests such a box in its own frame, through its inverse of
// the matrix, and transforms the face's normal by it; qcsg does the same (PK_TBOX), else
// four pixels of that column differ.
// compare: -W 81 -H 61
camera(eye = [6, -8, 5], center = [0, 0, 0.5], fov = 35);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) rotate([0, 0, 30]) cube([2, 1, 1.5]);
translate([-2, 1, 0]) rotate([20, 10, 45]) material(color = [0.2, 0.6, 0.8]) cube(1.2, center = true);
material(color = [0.5, 0.8, 0.3]) rotate([0, 0, 90]) translate([0, -3, 0]) cube([1, 1, 3]);
material(color = [0.9, 0.3, 0.3]) scale([1.5, 0.5, 1]) mirror([1, 0, 0]) translate([0.5, 3, 0]) cube(1);
