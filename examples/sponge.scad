// sponge.scad - a level-3 Menger sponge, built only by difference of cubes.
// Level k drills square tunnels of width 27/3^k through the centre of every cell of a
// 3^(k-1) x 3^(k-1) grid, along all three axes.  Level 3 subtracts 3 + 27 + 243 = 273 bars
// from one cube; the kernel evaluates the difference exactly, ray by ray.
//
//   qcsg render examples/sponge.scad -o sponge.png -W 640 -H 480
//   qcsg render examples/sponge.scad -D level=2 -o sponge2.png

level = 3;          // 0 = a plain cube; every level is 20 times as many small cubes
size  = 27;         // edge of the sponge
eps   = 0.5;        // the bars overshoot the cube, so their ends cut cleanly

// The bars of level k: for each cell of the grid, one bar along X, one along Y, one along Z.
module tunnels(k) {
    n = pow(3, k - 1);              // cells per side at this level
    s = size / n;                   // cell size
    w = s / 3;                      // tunnel width
    L = size + 2 * eps;             // bar length
    for (i = [0 : n - 1], j = [0 : n - 1]) {
        a = (i + 0.5) * s;          // the cell's centre on its first axis
        b = (j + 0.5) * s;          // ... and on its second
        translate([size / 2, a, b]) cube([L, w, w], center = true);     // along X
        translate([a, size / 2, b]) cube([w, L, w], center = true);     // along Y
        translate([a, b, size / 2]) cube([w, w, L], center = true);     // along Z
    }
}

material(color = [0.85, 0.45, 0.1], diffuse = 0.7, phong = 0.3)
    translate([-size / 2, -size / 2, 0])
        difference() {
            cube(size);
            for (k = [1 : level]) tunnels(k);
        }

material(color = [0.7, 0.72, 0.75], reflection = 0.1) plane(n = [0, 0, 1], d = -0.01);

camera(eye = [48, -62, 52], center = [0, 0, 11], fov = 34);
light(position = [60, -100, 120]);
light(position = [-80, -30, 50], color = [0.35, 0.35, 0.4], shadowless = true);
background([0.85, 0.88, 0.95]);
