// geometry-queries.scad - inside a module, bbox(), inside(), ray_hit() and volume() measure
// the module's children with the geometry kernel: exactly, or by seeded sampling.
// expect-echo: [[-1, -1, -1], [3, 1, 1]]
// expect-echo: [[2, 0, 0], [3, 1, 1]]
// expect-echo: true, false, true
// expect-echo: [4, [-1, 0, 0], [-1, 0, 0]]
// expect-echo: undef
// expect-echo: [4.18879, 0]
// expect-echo: true
// expect-echo: [[-5, -5, -5], [5, 5, 5]]
// expect-echo: undef
// expect-echo: undef, undef, undef
// expect-echo: [4.18879, 0]
// expect-warning: 33:6: bbox() measures the children of a module: it has no meaning outside one
// expect-warning: 35:28: volume(): samples must be a number from 1 to 1e9
// expect-warning: 35:44: volume(): samples must be a number from 1 to 1e9
// expect-warning: 35:58: volume(): seed must be a finite number
module measure() {
    echo(bbox());
    echo(bbox(1));
    echo(inside([0, 0, 0]), inside([1.5, 0, 0]), inside([2.5, 0.5, 0.5], 1));
    echo(ray_hit([-5, 0, 0], [1, 0, 0]));
    echo(ray_hit([-5, 5, 0], [1, 0, 0]));
    echo(volume(0));
    v = volume(undef, 20000, 1);
    echo(abs(v[0] - (4 / 3 * PI + 1)) < 4 * v[1] + 0.01);
    children();
}
measure() { sphere(1); translate([2, 0, 0]) cube(1); }
module centred() { b = bbox(); translate(-(b[0] + b[1]) / 2) children(); }
module show() { echo(bbox()); children(); }
show() centred() translate([7, 8, 9]) cube(10);
echo(bbox());
// a bad sample count or seed is a warning even where the volume is exact and needs neither
module bad_volume() { echo(volume(0, "x"), volume(0, 0), volume(0, 10, [1])); echo(volume(0, 10, -1e30)); children(); }
bad_volume() sphere(1);
