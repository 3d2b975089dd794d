// box-touch-intersection: the centre ray only touches an edge of a rotated box that is
// intersected with a sphere holding that edge: POV-Ray keeps the touch, a hit inside the
// other operand, so the graze must survive the intersection.
// compare: -W 81 -H 61
camera(eye = [6.182, -6.379, 4.254], center = [0, 0, 0], fov = 51);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) intersection() {
    rotate([-35, 45, -35]) translate([-0.5, 0, 0]) cube([1.78, 1.42, 1.79]);
    sphere(3);
}
