// staircase.scad - a spiral staircase: a central column, wedge-shaped treads placed by a
// `for` loop that turns and climbs a little at every step, balusters at the outer ends and a
// handrail of small spheres following the helix.
//
//   qcsg render examples/staircase.scad -o staircase.png -W 640 -H 480
//   qcsg render examples/staircase.scad -D steps=30 -D turn=18 -o tall.png

steps  = 20;        // number of treads
turn   = 24;        // degrees turned per step
rise   = 1.6;       // height climbed per step
inner  = 1.6;       // radius of the central column
outer  = 10;         // radius of the staircase
tread  = 0.5;       // thickness of a tread
post_h = 6;         // height of the balusters
top    = steps * rise;

wood  = [0.55, 0.3, 0.12];
steel = [0.6, 0.62, 0.66];

// One tread: a box from the column to the outer radius, cut to a wedge by two half-spaces.
// plane(n, d) keeps n . p <= d, so each plane keeps one side of a radial line.
module tread() {
    a = turn + 2;                   // each tread overlaps the next by 2 degrees
    intersection() {
        translate([0, -outer, 0]) cube([outer, 2 * outer, tread]);
        plane(n = [0, -1, 0], d = 0);                      // y >= 0
        rotate([0, 0, a]) plane(n = [0, 1, 0], d = 0);     // below the line at angle a
        cylinder(h = 3 * tread, r = outer, center = true); // the round outer edge
    }
}

// treads and balusters
for (i = [0 : steps - 1])
    rotate([0, 0, i * turn]) translate([0, 0, i * rise]) {
        material(color = wood, phong = 0.4, phong_size = 30) tread();
        material(color = steel, specular = 0.5, roughness = 0.02, metallic = 0.8)
            rotate([0, 0, turn / 2]) translate([outer - 0.5, 0, tread])
                cylinder(h = post_h, r = 0.15);
    }

// the handrail: spheres close together along the helix over the balusters' tops
material(color = wood, phong = 0.6, phong_size = 60)
    for (t = [0 : 0.1 : steps - 1])
        rotate([0, 0, (t + 0.5) * turn])
            translate([outer - 0.5, 0, t * rise + tread + post_h]) sphere(0.35);

// the column, with a ball on top, and the floor
material(color = steel, specular = 0.5, roughness = 0.02, metallic = 0.8)
    union() {
        cylinder(h = top + post_h, r = inner);
        translate([0, 0, top + post_h]) sphere(inner * 1.2);       // a ball on the top
    }
material(color = [0.85, 0.84, 0.8], diffuse = 0.8) plane(n = [0, 0, 1], d = 0);

camera(eye = [42, -55, 30], center = [0, 0, 19.5], fov = 38);
light(position = [60, -50, 120]);
light(position = [-60, -60, 40], color = [0.35, 0.35, 0.4], shadowless = true);
background([0.8, 0.86, 0.95]);
