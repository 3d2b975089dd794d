// flange.scad - a mechanical part: a pipe flange with a raised hub, a central bore and a bolt
// circle of counterbored holes placed by a `for` loop.  Every dimension is a variable at the
// top, in millimetres; change one and render again.
//
//   qcsg render examples/flange.scad -o flange.png -W 640 -H 480
//   qcsg render examples/flange.scad -D bolts=12 -o flange12.png

disc_r     = 50;    // outer radius of the flange disc
disc_h     = 12;    // thickness of the disc
hub_r      = 28;    // radius of the raised hub
hub_h      = 14;    // how far the hub stands above the disc
bore_r     = 18;    // the central bore
bolts      = 8;     // holes on the bolt circle
bolt_pcd_r = 39;    // radius of the bolt circle (half the pitch circle diameter)
hole_r     = 4.5;   // clearance hole for an M8 bolt
cbore_r    = 7.5;   // counterbore for the bolt head
cbore_d    = 5;     // counterbore depth
chamfer    = 2;     // 45-degree chamfer on the disc's top edge

eps = 0.5;          // cutters overshoot the faces they cut, so no surfaces coincide

module body() {
    union() {
        // The disc, its top edge chamfered by a cone frustum.
        cylinder(h = disc_h - chamfer, r = disc_r);
        translate([0, 0, disc_h - chamfer])
            cylinder(h = chamfer, r1 = disc_r, r2 = disc_r - chamfer);
        // The hub, with a small cone where it meets the disc (a fillet's stand-in).
        cylinder(h = disc_h + hub_h, r = hub_r);
        translate([0, 0, disc_h - 0.01]) cylinder(h = 4, r1 = hub_r + 3, r2 = hub_r);
    }
}

// One counterbored hole: a through hole, and a wider, shallow bore from the top face.
module counterbored_hole() {
    translate([0, 0, -eps]) cylinder(h = disc_h + 2 * eps, r = hole_r);
    translate([0, 0, disc_h - cbore_d]) cylinder(h = cbore_d + eps, r = cbore_r);
}

// Steel: a grey with a sharp, metal-tinted highlight.
material(color = [0.5, 0.55, 0.62], diffuse = 0.7, specular = 0.6, roughness = 0.01,
         metallic = 0.7)
    difference() {
        body();
        // the central bore, with a chamfer at its mouth
        translate([0, 0, -eps]) cylinder(h = disc_h + hub_h + 2 * eps, r = bore_r);
        translate([0, 0, disc_h + hub_h - 2]) cylinder(h = 2 + eps, r1 = bore_r, r2 = bore_r + 2 + eps);
        // the bolt circle: `bolts` holes, evenly spaced, half a pitch off the X axis
        for (i = [0 : bolts - 1])
            rotate([0, 0, (i + 0.5) * 360 / bolts])
                translate([bolt_pcd_r, 0, 0]) counterbored_hole();
    }

// the workbench
material(color = [0.12, 0.13, 0.15], diffuse = 0.8, reflection = 0.15) plane(n = [0, 0, 1], d = -0.01);

camera(eye = [95, -120, 110], center = [0, 0, 4], fov = 31);
light(position = [150, -80, 250]);
light(position = [-150, -120, 80], color = [0.5, 0.5, 0.55], shadowless = true);
background([0.2, 0.22, 0.25]);
