module post(h = 10, r = 1) {
    cylinder(h = h, r = r);
    translate([0, 0, h]) sphere(r * 1.5);
}
post();
translate([5, 0, 0]) post(h = 4);
module row(n) {
    module one(i) translate([i * 3, 0, 0]) cube(1);   // local to row
    for (i = [0 : n - 1]) one(i);
}
row(2);
