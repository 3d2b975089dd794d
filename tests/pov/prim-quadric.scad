// prim-quadric: general quadrics in POV-Ray's coefficient order: an ellipsoid quadric
// (bounded on its own), a cylinder along x with cross terms, clipped.
camera(eye = [6, -9, 6], center = [0, 0, 0], fov = 35);
light(position = [6, -8, 12]);
background([0.2, 0.25, 0.25]);
material(color = [0.9, 0.7, 0.2]) translate([-2, 0, 0]) quadric(a = 1, b = 4, c = 2, j = -1.5);
material(color = [0.3, 0.6, 0.9]) intersection() {
    quadric(coef = [0, 1, 1, 0, 0, 0.5, 0, 0, 0, -0.6]);
    translate([1.5, 0, 0]) cube([3, 3, 3], center = true);
}
