// logo.scad - the classic CSG logo: a sphere with three axis-aligned cylinders cut away.
// Plain OpenSCAD; qcsg evaluates it to exact solids (no facets).
difference() {
    intersection() {
        cube(15, center = true);
        sphere(10);
    }
    for (r = [[0, 0, 0], [90, 0, 0], [0, 90, 0]])
        rotate(r) cylinder(h = 30, r = 5, center = true);
}
echo("the CSG logo: a cube intersected with a sphere, minus three cylinders");
