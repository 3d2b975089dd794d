// unbounded-inverse: quadrics whose inside is unbounded on every side (a negated cylinder,
// the outside of a one-sheet hyperboloid) as direct operands of intersections: POV-Ray
// 3.7 bounds these wrongly unless written inverted (reference 13.1), which the exporter does.
camera(eye = [5, -8, 5], center = [0, 0, 0], fov = 35);
light(position = [4, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.9, 0.8, 0.4]) intersection() {
    sphere(2);
    quadric(coef = [-1, 0, -1, 0, 0, 0, 0, 0, 0, 1]);
}
translate([0, 3, 0]) material(color = [0.4, 0.8, 0.9]) intersection() {
    quadric(coef = [-1, -1, 1, 0, 0, 0, 0, 0, 0, 0.3]);
    cube(2, center = true);
}
