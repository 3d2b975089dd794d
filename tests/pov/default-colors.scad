// default-colors: a script with color() names, hex codes and vectors (sRGB, exported as
// srgb) but no camera and no lights.
color("tomato") cube([4, 4, 2]);
color("#3070c0") translate([5, 0, 0]) sphere(2);
color([0.2, 0.7, 0.3]) translate([0, 5, 0]) cylinder(h = 4, r1 = 2, r2 = 0.5);
translate([5, 5, 0]) cube(2);
