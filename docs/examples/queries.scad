// centre anything on the origin, whatever its size and place
module centred() {
    b = bbox();                        // [[xmin, ymin, zmin], [xmax, ymax, zmax]]
    translate(-(b[0] + b[1]) / 2) children();
}
module report() {
    echo(box = bbox(), volume = volume());
    echo(inside([0, 0, 0]), ray_hit([-20, 0, 0], [1, 0, 0]));
    children();
}
report() centred() translate([7, 8, 9]) difference() {
    cube(10);
    sphere(3);
}
