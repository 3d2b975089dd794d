// Everything below z = 1: the half-space n . p <= d.
intersection() {
    sphere(3);
    plane(n = [0, 0, 1], d = 1);               // cuts the top off the sphere
}
