// csg-random: three random CSG trees, three deep, of spheres, ellipsoids, boxes, cylinders
// and cones under random translations, rotations and shears (rands with fixed seeds), so
// the export and the renderer meet combinations nobody wrote by hand.  Each node draws its
// own numbers from its seed; its kids' seeds follow from it.
camera(eye = [10, -13, 9], center = [0, 0, 0.5], fov = 45);
light(position = [20, -30, 40]);
background([0.15, 0.15, 0.2]);

module prim(r) {
    if (r[1] < 0.2) sphere(0.5 + 1.5 * r[2]);
    else if (r[1] < 0.4) cube([0.5 + 2.5 * r[2], 0.5 + 2.5 * r[3], 0.5 + 2.5 * r[4]], center = r[5] < 0.5);
    else if (r[1] < 0.6) cylinder(h = 0.5 + 3.5 * r[2], r = 0.2 + 1.3 * r[3], center = true);
    else if (r[1] < 0.8) cylinder(h = 0.5 + 3.5 * r[2], r1 = 0.2 + 1.3 * r[3], r2 = r[4], center = true);
    else scale([0.5 + 1.5 * r[2], 0.5 + 1.5 * r[3], 0.5 + 1.5 * r[4]]) sphere(1);
}

module placed(r) {
    if (r[6] < 0.3) translate([4 * r[7] - 2, 4 * r[8] - 2, 4 * r[9] - 2]) children();
    else if (r[6] < 0.6) rotate([360 * r[7], 360 * r[8], 360 * r[9]]) children();
    else if (r[6] < 0.7) multmatrix([[1, r[7] - 0.5, 0, 0], [0, 1, r[8] - 0.5, 0], [0, 0, 1, 0]]) children();
    else children();
}

module tree(d, seed) {
    r = rands(0, 1, 10, seed);
    k = [for (i = [1:3]) floor(rands(0, 1e6, 1, seed + i)[0])];
    placed(r)
        if (d == 0 || r[0] < 0.3) prim(r);
        else if (r[1] < 0.33) union() { tree(d - 1, k[0]); tree(d - 1, k[1]); tree(d - 1, k[2]); }
        else if (r[1] < 0.66) intersection() { tree(d - 1, k[0]); tree(d - 1, k[1]); }
        else difference() { tree(d - 1, k[0]); tree(d - 1, k[1]); tree(d - 1, k[2]); }
}

material(color = [0.85, 0.6, 0.3], phong = 0.5) tree(3, 61);
material(color = [0.3, 0.7, 0.9]) translate([3, 2, 0]) tree(3, 13);
material(color = [0.6, 0.9, 0.4], phong = 1) translate([-3, -1, 1]) tree(3, 23);
