// camera-vector-viewall: the 6-value --camera (eye, centre) with --viewall and
// --autocenter on a model away from the origin.
// compare: --camera=10,-10,8,0,0,0 --viewall --autocenter -W 80 -H 64
translate([20, 5, 3]) {
    cube([4, 3, 2]);
    translate([2, 1.5, 2]) sphere(1.2);
}
