// cylinder-tangent: orthographic views whose pixel centres fall exactly on the silhouettes of
// unit cylinders (a pixel is 1/42 unit at this size, and each axis lies a whole number of
// pixels from a column centre), so every ray of those columns is a tangent and rounding
// decides hit or miss.  POV-Ray decides it in its cylinder's canonical frame, through the
// Trans it builds from the cylinder's end points (its first point is the apex: the frame is
// turned by acos(-1), whose sine is not 0) and the transform; qcsg decides such rays the same
// way (csg/prim.c pov_cyl_span) and shades them with POV-Ray's normal, else about half of
// those pixels differ.  This view sees a cylinder along z turned about its own axis (the
// world-axis test); cylinder-tangent-tilted.scad a tilted one (the general quadric test).
// compare: -W 203 -H 147
camera(eye = [6, -7, 5], center = [0, 0, 0], up = [0, 0, 1], projection = "orthographic", height = 3.5);
light(position = [5, -8, 9]);
background([0.9, 0.9, 0.85]);
material(color = [0.4, 0.5, 0.9]) rotate([0, 0, 30]) cylinder(h = 4, r = 1, center = true);
