// mesh-import.scad - import() reads ASCII and binary STL and OFF beside the script; the
// kernel measures the meshes as solids: exact volume, bounds, inside, first hit, and a
// mesh combined with quadrics.
// expect-echo: [0.166667, 0], [[0, 0, 0], [1, 1, 1]]
// expect-echo: [1, 0], [[0, 0, 0], [1, 1, 1]]
// expect-echo: [1, 0], [[0, 0, 0], [1, 1, 1]]
// expect-echo: [8, 0], [[0, 0, 0], [2, 2, 2]]
// expect-echo: true, false, [5, [0, 0.5, 0.5], [-1, 0, 0]]
// expect-echo: false, true, [5.5, [0.5, 0.5, 0.5], [-1, 0, 0]]
// expect-echo: true, true
module measure() { echo(volume(), bbox()); children(); }
measure() import("mesh/tetra.stl");
measure() import("mesh/cube-bin.stl");
measure() import(file = "mesh/cube.off");
measure() scale(2) import("mesh/cube.off");
module probe(p, q) {
    echo(inside(p), inside(q), ray_hit([-5, 0.5, 0.5], [1, 0, 0]));
    children();
}
probe([0.5, 0.5, 0.5], [1.5, 0.5, 0.5]) import("mesh/cube-bin.stl");
// the cube minus a slab of it: the first hit is the cut face, facing back at the ray
probe([0.1, 0.5, 0.5], [0.9, 0.5, 0.5]) difference() {
    import("mesh/cube.off");
    translate([-1, -1, -1]) cube([1.5, 3, 3]);
}
module both() {
    v = volume(undef, 40000, 3);    // sampled: the union of a mesh and a sphere
    echo(abs(v[0] - (1 + 4 / 3 * PI * 0.125 * 7 / 8)) < 4 * v[1] + 0.01, v[1] > 0);
    children();
}
both() union() { import("mesh/cube.off"); translate([1, 1, 1]) sphere(0.5); }
