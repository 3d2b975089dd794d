// camera-gimbal-ortho: the gimbal --camera with --projection=o and --viewall on a scene
// without camera() or lights, at 5:3.
// compare: --camera=0,0,0,70,0,140,30 --projection=o --viewall -W 100 -H 60
union() {
    cylinder(h = 6, r = 2);
    translate([0, 0, 6]) sphere(2.5);
    rotate([0, 90, 0]) cylinder(h = 10, r = 1, center = true);
}
