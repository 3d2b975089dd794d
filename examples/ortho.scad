// ortho.scad - an orthographic technical view: a pillow-block bearing housing seen along the
// isometric direction (1, -1, 1), as in an engineering drawing.  An orthographic camera keeps
// parallel edges parallel and sizes true to scale across the picture: `height` is the height
// of the view in world units (millimetres here), whatever the distance.
//
//   qcsg render examples/ortho.scad -o ortho.png -W 640 -H 480
//   qcsg render examples/ortho.scad -D view=1 -o front.png     (view=1: straight from the front)

view = 0;           // 0: isometric, 1: front elevation, 2: plan (from above)

base_l = 120;       // base plate: length (X), width (Y), thickness (Z)
base_w = 40;
base_t = 12;
axis_h = 42;        // height of the shaft axis above the floor
body_r = 30;        // outer radius of the housing around the shaft
bore_r = 17;        // the bore for the bearing
boss_l = 40;        // length of the housing along the shaft (Y)
slot_w = 11;        // the bolt slots in the feet
slot_l = 20;
eps    = 1;         // cutters overshoot

module housing() {
    difference() {
        union() {
            translate([-base_l / 2, -base_w / 2, 0]) cube([base_l, base_w, base_t]);
            // the web that carries the ring, and the ring itself (along Y)
            translate([-body_r, -base_w / 2, 0]) cube([2 * body_r, base_w, axis_h]);
            translate([0, 0, axis_h]) rotate([90, 0, 0]) cylinder(h = boss_l, r = body_r, center = true);
            // a grease nipple boss on top
            translate([0, 0, axis_h + body_r - 3]) cylinder(h = 9, r = 5);
        }
        // the bore, right through
        translate([0, 0, axis_h]) rotate([90, 0, 0])
            cylinder(h = boss_l + 2 * eps, r = bore_r, center = true);
        // a shallow recess at each end of the bore for the seals
        for (s = [-1, 1])
            translate([0, s * boss_l / 2, axis_h]) rotate([90, 0, 0])
                cylinder(h = 6, r = bore_r + 4, center = true);
        // the bolt slots: a box with round ends, one in each foot
        for (s = [-1, 1])
            translate([s * (base_l / 2 - 16), 0, -eps]) hull_slot();
        // the grease hole
        translate([0, 0, axis_h]) cylinder(h = body_r + 10, r = 2);
    }
}

// A slot with round ends (what hull() of two cylinders would give in OpenSCAD: qcsg has
// no hull, so a box and two cylinders).
module hull_slot() {
    h = base_t + 2 * eps;
    translate([-(slot_l - slot_w) / 2, -slot_w / 2, 0]) cube([slot_l - slot_w, slot_w, h]);
    for (s = [-1, 1]) translate([s * (slot_l - slot_w) / 2, 0, 0]) cylinder(h = h, r = slot_w / 2);
}

material(color = [0.62, 0.7, 0.8], diffuse = 0.7, ambient = 0.25, specular = 0.15)
    housing();

// Per `view`: where the camera looks from, the point it looks at, the height of the view.
// (The plan view's eye is a hair off the axis: looking straight down +Z's `up` is undefined.)
eyes    = [[300, -300, 325], [0, -400, 40], [0, -0.01, 400]];
centers = [[0, 0, 25], [0, 0, 40], [0, 0, 0]];
heights = [135, 100, 100];
camera(eye = eyes[view], center = centers[view], projection = "orthographic",
       height = heights[view]);
// A key light from high above and a soft fill from the right, so that the top, the right
// and the front faces read as three different greys, as in a shaded drawing.
light(position = [100, -150, 600], shadowless = true);
light(position = [500, -100, 50], color = [0.45, 0.45, 0.5], shadowless = true);
background([1, 1, 1]);
