// camera-ortho-default: OpenSCAD's default view with --projection=o (orthographic, sized
// from the distance), default lights and colours.
// compare: --projection=o -W 90 -H 60
difference() {
    cube([20, 10, 6], center = true);
    translate([0, 0, 3]) sphere(5);
}
