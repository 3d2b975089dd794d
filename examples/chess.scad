// chess.scad - two chess pieces turned from quadrics on a checkered board.
// The pawn is a stack of solids of revolution: a cylinder foot, a cone frustum, a flattened
// ellipsoid ring, a waisted stem (a hyperboloid of one sheet), a collar and a ball.  The bishop
// adds a mitre: an ellipsoid with a slanted slot cut out by a thin box, and a small knob.
//
//   qcsg render examples/chess.scad -o chess.png -W 640 -H 480

square = 4;                 // size of one board square
ivory  = [0.9, 0.85, 0.7];
ebony  = [0.08, 0.07, 0.07];

// A polished finish shared by both pieces.
module polish(c) material(color = c, phong = 0.9, phong_size = 80, reflection = 0.05) children();

module pawn() {
    union() {
        cylinder(h = 0.4, r = 1.5);                                    // foot
        translate([0, 0, 0.4]) cone(h = 0.5, r1 = 1.5, r2 = 1.2);      // base slope
        translate([0, 0, 0.95]) ellipsoid([1.25, 1.25, 0.3]);          // base ring
        // The stem: waist radius 0.45 at z = 2, widening both ways.
        translate([0, 0, 2]) hyperboloid(r = 0.45, c = 0.9, h = 2.2);
        translate([0, 0, 3.1]) ellipsoid([0.95, 0.95, 0.15]);          // collar
        translate([0, 0, 3.85]) sphere(0.8);                           // head
    }
}

module bishop() {
    union() {
        cylinder(h = 0.4, r = 1.6);
        translate([0, 0, 0.4]) cone(h = 0.5, r1 = 1.6, r2 = 1.25);
        translate([0, 0, 0.95]) ellipsoid([1.3, 1.3, 0.3]);
        // a taller stem: a hyperboloid whose waist sits high, at z = 3.6
        intersection() {
            translate([0, 0, 3.6]) hyperboloid(r = 0.4, c = 1.1, h = 6, bounded = false);
            translate([0, 0, 1]) cylinder(h = 3.6, r = 1.5);
        }
        translate([0, 0, 4.55]) ellipsoid([0.95, 0.95, 0.15]);          // collar
        translate([0, 0, 5.65])
            difference() {
                ellipsoid([0.75, 0.75, 1.1]);                          // the mitre
                rotate([0, 40, 0]) translate([0.45, 0, 0.55]) cube([0.22, 3, 1.6], center = true);
            }
        translate([0, 0, 6.9]) sphere(0.25);                           // knob
    }
}

// The board: 6 x 6 squares, alternating colours by the parity of i + j.
for (i = [0 : 5], j = [0 : 5])
    translate([(i - 3) * square, (j - 3) * square, -0.6])
        material(color = (i + j) % 2 == 0 ? [0.75, 0.72, 0.62] : [0.25, 0.15, 0.08],
                 phong = 0.3, reflection = 0.12)
            cube([square, square, 0.6]);

translate([-2, -2, 0]) scale(1.35) polish(ivory) pawn();
translate([ 2.5, 2, 0]) rotate([0, 0, -35]) scale(1.35) polish(ebony) bishop();   // slot towards us

// A table far below, so the board does not float in the void.
material(color = [0.3, 0.32, 0.36]) plane(n = [0, 0, 1], d = -3);

camera(eye = [6, -22, 13], center = [0, 0.5, 3.5], fov = 38);
light(position = [-20, -25, 40]);
light(position = [25, -10, 15], color = [0.4, 0.4, 0.45], shadowless = true);
background([0.1, 0.1, 0.12]);
