// quadric: a general quadric (hyperboloid of one sheet) clipped by a box, an ellipsoid
// and a capped paraboloid.
camera(eye = [8, -10, 7], center = [0, 0, 0.5], up = [0, 0, 1], fov = 35);
light(position = [6, -9, 14]);
background([0.25, 0.2, 0.2]);
material(color = [0.3, 0.7, 0.9])
    intersection() {
        quadric(coef = [1, 1, -1, 0, 0, 0, 0, 0, 0, -0.5]);
        cube([4, 4, 3], center = true);
    }
translate([0, 3, 0]) material(color = [0.9, 0.5, 0.2]) ellipsoid(r = [1.5, 1, 0.7]);
translate([3, 0, -1]) material(color = [0.5, 0.9, 0.4]) paraboloid(r = 1, h = 2);
