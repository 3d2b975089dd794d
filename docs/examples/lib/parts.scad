// parts.scad - a small library for the include/use examples.
bolt_len = 10;
module bolt(len = bolt_len) {
    cylinder(h = len, r = 1);
    translate([0, 0, len]) cylinder(h = 1, r = 2);
}
function bolt_mass(len = bolt_len) = len * 0.5;
echo("parts.scad ran");      // runs with include, not with use
bolt();                      // likewise: geometry only with include
