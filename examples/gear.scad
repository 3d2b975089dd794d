// gear.scad - a parametric spur gear, meant to be swept from the command line with -D.
// Every dimension follows from a few parameters: the tooth count, the module (the tooth
// size: pitch diameter = module x teeth), the face width, and the number of lightening
// holes.  -D sets any top-level variable before the script runs, as in OpenSCAD, e.g.:
//
//   qcsg render examples/gear.scad -o gear.png -W 640 -H 480
//   for t in 10 16 24 40; do
//       qcsg render examples/gear.scad -D teeth=$t -o gear-$t.png -W 320 -H 240
//   done
//   qcsg render examples/gear.scad -D teeth=30 -D holes=6 -D 'tint=[0.2,0.4,0.8]' -o blue.png
//
// (The teeth are straight-sided with round tips: a picture of a gear, not an involute profile.)

teeth = 30;                 // number of teeth (at least 6)
mod   = 1.5;                // module, mm: the tooth size
width = 8;                  // face width (thickness)
holes = 5;                  // lightening holes in the web (0 for a solid web)
bore  = 5;                  // shaft radius (smaller on a small gear, to fit its hub)
tint  = [0.75, 0.55, 0.2];  // brass

pitch_r = mod * teeth / 2;          // pitch circle radius
root_r  = pitch_r - 1.25 * mod;     // bottom of the tooth gaps
tip_r   = pitch_r + mod;            // top of the teeth
hub_r   = min(bore + 2 * mod, root_r - mod);   // small gears: the hub fits inside
shaft_r = min(bore, hub_r - mod);
rim_r   = root_r - 1.5 * mod;       // inner edge of the rim
tooth_w = 3.14159 * mod / 2;        // tooth width on the pitch circle: half the pitch
eps     = 0.5;

assert(teeth >= 6, "gear: teeth must be at least 6");

// One tooth, pointing along +X: a box from inside the root to near the tip, with a round
// end made by a cylinder, both cut to the tip circle.
module tooth() {
    len = tip_r - root_r + mod;
    translate([root_r - mod, -tooth_w / 2, 0]) cube([len - tooth_w / 2, tooth_w, width]);
    translate([tip_r - tooth_w / 2, 0, 0]) cylinder(h = width, r = tooth_w / 2);
}

module gear() {
    difference() {
        union() {
            cylinder(h = width, r = root_r);
            intersection() {
                for (i = [0 : teeth - 1]) rotate([0, 0, i * 360 / teeth]) tooth();
                translate([0, 0, -eps]) cylinder(h = width + 2 * eps, r = tip_r);
            }
            translate([0, 0, -mod]) cylinder(h = width + 2 * mod, r = hub_r);   // hub, proud
        }
        // the web is thinner than the rim: a recess on each face between hub and rim
        if (rim_r > hub_r + mod) {
            for (z = [-eps, width - 1.5])
                translate([0, 0, z]) difference() {
                    cylinder(h = 1.5 + eps, r = rim_r);
                    translate([0, 0, -eps]) cylinder(h = 2 + 2 * eps, r = hub_r + 1);
                }
            // lightening holes, evenly spaced between hub and rim
            if (holes > 0) {
                hole_r = min((rim_r - hub_r) / 2 - 1, 0.8 * 3.14159 * (rim_r + hub_r) / 2 / holes / 2);
                for (i = [0 : holes - 1])
                    rotate([0, 0, i * 360 / holes]) translate([(rim_r + hub_r) / 2, 0, -eps])
                        cylinder(h = width + 2 * eps, r = hole_r);
            }
        }
        // the bore and its keyway
        translate([0, 0, -mod - eps]) cylinder(h = width + 2 * mod + 2 * eps, r = shaft_r);
        translate([shaft_r - 1, -1.5, -mod - eps]) cube([2.5, 3, width + 2 * mod + 2 * eps]);
    }
}

material(color = tint, diffuse = 0.7, specular = 0.6, roughness = 0.02, metallic = 0.9)
    translate([0, 0, mod]) gear();
material(color = [0.2, 0.2, 0.22], reflection = 0.15) plane(n = [0, 0, 1], d = -0.01);

// The camera moves back with the gear's size, so every tooth count fills the picture.
camera(eye = [1.5, -2.2, 2.6] * (tip_r + 10), center = [0, 0, 1], fov = 25);
light(position = [3, -2, 6] * tip_r);
light(position = [-4, -3, 2] * tip_r, color = [0.4, 0.4, 0.45], shadowless = true);
background([0.12, 0.13, 0.16]);
echo(teeth = teeth, pitch_diameter = 2 * pitch_r, outside_diameter = 2 * tip_r);
