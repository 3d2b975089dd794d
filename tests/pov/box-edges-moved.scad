// box-edges-moved: a moved box whose far faces meet rays through the look-at point at this
// odd size: POV-Ray's bounding tree times a far face as (lo - o)/d plus size/d, in float then
// double, and qcsg must miss the same edge rays (docs/geometry.md, "Intervals").
// compare: -W 203 -H 147
ox = 0.1; oy = -0.7;
camera(eye = [ox + 6, oy - 8, 5], center = [ox + 2, oy + 1, 0.5], fov = 35);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) translate([ox, oy, 0]) cube([2, 1, 1.5]);
translate([-2, 1, 0]) material(color = [0.2, 0.6, 0.8]) sphere(0.6);
