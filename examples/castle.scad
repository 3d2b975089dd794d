// castle.scad - a plain OpenSCAD script: no camera, no lights, no qcsg extension.  It runs
// unchanged in OpenSCAD 2021.01, and qcsg renders it the way OpenSCAD shows it: its default
// view (the camera framed on the model), its two lights fixed to the camera, and colours
// given with color().  Compare:
//
//   qcsg render examples/castle.scad -o castle.png -W 640 -H 480
//   openscad -o castle-openscad.png --imgsize=640,480 examples/castle.scad
//
// Things to try: taller walls (wall_h), a bigger plan (side), fatter towers (tower_r).
// `$fn` makes OpenSCAD's circles smoother; qcsg has no facets, so it ignores it.

wall_h   = 12;      // height of the curtain walls
wall_t   = 2;       // their thickness
side     = 40;      // the castle's square plan
tower_r  = 5;       // tower radius
tower_h  = 20;      // tower height
merlon   = 2;       // size of the battlements' teeth

// A row of battlement teeth along X, `len` long, on top of a wall at height h.
module battlements(len, h) {
    for (x = [merlon / 2 : 2 * merlon : len - merlon])
        translate([x, -0.01, h]) cube([merlon, wall_t + 0.02, merlon]);
}

module wall(len) {
    cube([len, wall_t, wall_h]);
    battlements(len, wall_h);
}

module tower() {
    color("LightGrey") difference() {
        cylinder(h = tower_h, r = tower_r);
        // slit windows, one on each side
        for (a = [0 : 90 : 270])
            rotate([0, 0, a]) translate([tower_r - 1, -0.4, tower_h * 0.55])
                cube([2, 0.8, 3]);
    }
    color("FireBrick") translate([0, 0, tower_h]) cylinder(h = 8, r1 = tower_r + 1, r2 = 0);
}

// The four walls, around the square.
color("Silver")
    for (a = [0 : 90 : 270])
        rotate([0, 0, a]) translate([-side / 2, -side / 2, 0]) wall(side);

// A tower on every corner.
for (x = [-1, 1], y = [-1, 1])
    translate([x * side / 2, y * side / 2, 0]) tower();

// The keep: a tall block in the middle with a gate cut into its front.
color("Gainsboro") difference() {
    translate([-8, -8, 0]) cube([16, 16, 24]);
    translate([-2.5, -9, -1]) cube([5, 4, 8]);
    translate([0, -9, 7]) rotate([-90, 0, 0]) cylinder(h = 4, r = 2.5);
}
color("SteelBlue") translate([0, 0, 24]) cylinder(h = 10, r1 = 9, r2 = 0);

// The gate in the front wall.
color("SaddleBrown") translate([-4, -side / 2 - 0.5, 0]) cube([8, 1, 7]);
