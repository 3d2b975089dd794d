// quadrics.scad - every quadric family qcsg traces exactly, side by side on a plane.
// Each solid is a surface of degree 2 (docs/language.md section 19).  Front row, left to
// right: ellipsoid, cylinder, cone, paraboloid.  Back row: hyperboloid of one sheet, of two
// sheets, a hyperbolic paraboloid (a saddle, from the general quadric() clipped by a cylinder),
// and an elliptic cone from quadric() with a mixed term.  The floor is the plane family.
//
//   qcsg render examples/quadrics.scad -o quadrics.png -W 640 -H 480

gap = 7;            // distance between the solids' centres

// One colour per family, with a plastic-like highlight.
module paint(c) material(color = c, phong = 0.7, phong_size = 60) children();

// ---- front row: z = 0 is the floor, every solid stands on it --------------------------------
translate([-1.5 * gap, 0, 2])
    paint([0.8, 0.15, 0.1]) ellipsoid([3, 2, 2]);                       // semi-axes x, y, z
translate([-0.5 * gap, 0, 0])
    paint([0.9, 0.6, 0.05]) cylinder(h = 4.5, r = 2);
translate([0.5 * gap, 0, 0])
    paint([0.2, 0.65, 0.15]) cone(h = 5, r = 2.5);                       // apex at the top
translate([1.5 * gap, 0, 0])
    paint([0.1, 0.45, 0.8]) paraboloid(r = 2.5, h = 5);                  // a solid cup

// ---- back row --------------------------------------------------------------------------------
translate([-1.5 * gap, gap, 0])
    paint([0.6, 0.2, 0.7]) hyperboloid(r = 1.2, c = 1.6, h = 6, center = false);  // a waist
translate([-0.5 * gap, gap, 0])
    paint([0.85, 0.35, 0.5]) hyperboloid(r = 0.9, c = 1.2, h = 5.5, sheets = 2, center = false);
translate([0.5 * gap, gap, 3])
    paint([0.15, 0.6, 0.6])
        intersection() {
            // The saddle z = (x^2 - y^2) / 4, solid below it.  quadric() is inside where
            // a x^2 + b y^2 + ... + i z + j <= 0: here -x^2/4 + y^2/4 + z <= 0.
            quadric(a = -0.25, b = 0.25, i = 1);
            cylinder(h = 6, r = 2.5, center = true);
        }
translate([1.5 * gap, gap, 0])
    paint([0.9, 0.45, 0.1])
        intersection() {
            // x^2 + y^2 + xy - (z - 5)^2 / 4 <= 0: a cone with an elliptic, tilted section.
            quadric(a = 1, b = 1, c = -0.25, d = 1, i = 2.5, j = -6.25);
            translate([0, 0, 0.01]) cylinder(h = 4.9, r = 4);
        }

// ---- the plane family: a floor (the half-space z <= 0) ---------------------------------------
material(color = [0.8, 0.8, 0.8], diffuse = 0.7, reflection = 0.1)
    plane(n = [0, 0, 1], d = 0);

camera(eye = [8, -30, 26], center = [0, 3.5, 1.5], fov = 35);
light(position = [30, -40, 60]);
light(position = [-40, -20, 30], color = [0.3, 0.3, 0.35], shadowless = true);
background([0.85, 0.88, 0.95]);
