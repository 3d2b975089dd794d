paraboloid(r = 2, h = 4);                      // a cup: radius 2 at height 4
translate([6, 0, 0]) intersection() {          // an unbounded one, clipped by CSG
    paraboloid(r = 1, h = 1, bounded = false);
    cube([4, 4, 9], center = true);
}
