// colors: OpenSCAD's color() gives display (sRGB) colours - a name, a hex code, a vector -
// which qcsg decodes as POV-Ray decodes srgb; material(color=...) is linear as POV-Ray's rgb.
camera(eye = [4, -11, 6], center = [0, 0, 0.5], up = [0, 0, 1], fov = 35);
light(position = [-3, -8, 10]);
background([0.1, 0.1, 0.1]);
translate([-2.5, 0, 0]) color("orange") sphere(1);
color("#3080c0") cube([1.6, 1.6, 1.6], center = true);
translate([2.5, 0, -0.8]) color([0.2, 0.5, 0.3]) cylinder(h = 2, r = 0.8);
translate([0, 2.5, 0]) material(color = [0.2, 0.5, 0.3], phong = 0.4) sphere(0.9);
