// x^2 + y^2 - z^2 - 1 <= 0 (a one-sheet hyperboloid), clipped by a cube.
intersection() {
    quadric(coef = [1, 1, -1, 0, 0, 0, 0, 0, 0, -1]);
    cube(4, center = true);
}
translate([6, 0, 0]) quadric(a = 1, b = 4, c = 9, j = -9);   // the ellipsoid [3, 1.5, 1]
