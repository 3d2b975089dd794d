// towers.scad - a power station: cooling towers are hyperboloids of one sheet, the shape a
// real tower has because straight steel bars can build it.  Each tower is a thin shell, a
// hyperboloid minus a slightly narrower one, so from above you can see into it.  The chimney
// is a stack of cone frustums painted in bands; the turbine hall is boxes and a half
// cylinder.  A scene built from exact quadrics, with no facets anywhere.
//
//   qcsg render examples/towers.scad -o towers.png -W 640 -H 480
//   qcsg render examples/towers.scad -D waist=14 -o slender.png

waist  = 17;        // radius of a tower at its narrowest
height = 70;        // tower height
shell  = 0.8;       // wall thickness
c      = 38;        // the hyperboloid's vertical scale: smaller c, stronger curve
concrete = [0.72, 0.7, 0.66];

// The waist sits at 3/4 of the height, as on most towers: centre the hyperboloid there and
// clip it to the slab from the ground to the top.
module tower() {
    w = 0.75 * height;
    intersection() {
        difference() {
            translate([0, 0, w]) hyperboloid(r = waist, c = c, bounded = false);
            translate([0, 0, w]) hyperboloid(r = waist - shell, c = c * (waist - shell) / waist,
                                             bounded = false);
        }
        translate([0, 0, 0.01]) cylinder(h = height, r = 4 * waist);
    }
}

// The chimney: six bands, alternately red and white, tapering upwards.
module chimney(h = 95, r0 = 4, r1 = 2.5, bands = 6) {
    for (i = [0 : bands - 1])
        material(color = i % 2 == 0 ? [0.8, 0.8, 0.78] : [0.75, 0.12, 0.08], diffuse = 0.7)
            translate([0, 0, i * h / bands])
                cylinder(h = h / bands, r1 = r0 + (r1 - r0) * i / bands,
                         r2 = r0 + (r1 - r0) * (i + 1) / bands);
}

module hall() {
    material(color = [0.55, 0.6, 0.68], diffuse = 0.7) {
        translate([-30, -12, 0]) cube([60, 24, 18]);
        // a barrel roof: half of a cylinder lying along X, cut by the half-space z >= 18
        intersection() {
            translate([0, 0, 18]) rotate([0, 90, 0]) cylinder(h = 60, r = 12, center = true);
            plane(n = [0, 0, -1], d = -18);
        }
    }
}

material(color = concrete, diffuse = 0.75) {
    translate([-45, 40, 0]) tower();
    translate([10, 65, 0]) tower();
}
translate([75, 35, 0]) chimney();
translate([40, -5, 0]) rotate([0, 0, -10]) hall();

material(color = [0.42, 0.5, 0.3], diffuse = 0.8) plane(n = [0, 0, 1], d = 0);   // fields

camera(eye = [140, -220, 85], center = [5, 30, 30], fov = 36);
light(position = [600, -300, 600], color = [1, 0.95, 0.85]);
light(position = [-500, -400, 200], color = [0.3, 0.33, 0.4], shadowless = true);
background([0.62, 0.75, 0.9]);
