module pair(gap = 5) {
    echo(children = $children);
    children(0);
    translate([gap, 0, 0]) children(1);
}
pair() { cube(1); sphere(1); }
module pick() {
    children([0, 2]);        // a vector of indices
    children([1 : 1]);       // or a range
}
pick() { cube(1); cube(2); cube(3); }
module ancestry() echo(parent_module(0), parent_module(1), $parent_modules);
module wrapper() ancestry();
wrapper();
