// hello.scad - a first model: a rounded block with a hole.
size = 20;
echo(str("block of ", size, " units"));
difference() {
    intersection() {
        cube(size, center = true);
        sphere(r = size * 0.7);
    }
    cylinder(h = size + 2, r = size / 4, center = true);
}
