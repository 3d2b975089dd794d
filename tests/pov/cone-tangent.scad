// cone-tangent: an orthographic view along y whose pixel centres fall exactly on the
// silhouettes of cones (a pixel is 1/21 unit at this size, each axis lies a whole number of
// pixels from the centre column, and the sides slope one pixel, or half a pixel, per row),
// and on their ends' planes, so that rounding decides hit or miss on many rays.  POV-Ray
// decides them in its cone's canonical frame (x^2 + y^2 = z^2, z from dist to 1, the bigger
// end moved to the apex, the origin at the tip), through the Trans it builds; qcsg decides
// such rays the same way (csg/prim.c pov_cyl_span) and shades them with POV-Ray's normal.
// The cones are turned about their axes, which turns their frames too (bbox-faces*.scad
// have rims on the faces of POV-Ray's bounding boxes instead); the frustum's top lies half
// a pixel off the rows: a ray along an end's plane that rounding puts just outside the
// solid's box is not tested, where POV-Ray's frame, turned by a part of 1e-16, can still
// meet the rim (docs/geometry.md).
// compare: -W 203 -H 147
camera(eye = [0, -10, 0], center = [0, 0, 0], up = [0, 0, 1], projection = "orthographic", height = 7);
light(position = [5, -8, 9]);
background([0.9, 0.9, 0.85]);
// a pointed cone, its big end first (POV-Ray keeps its ends)
material(color = [0.4, 0.5, 0.9]) translate([-2, 0, 0]) rotate([0, 0, 30])
    cylinder(h = 2, r1 = 2, r2 = 0, center = true);
// an open frustum, its small end first (POV-Ray swaps them), cut by a ball
material(color = [0.9, 0.6, 0.3]) difference() {
    translate([52 / 21, 0, -1]) rotate([0, 0, 30])
        cylinder(h = 2 + 1 / 42, r1 = 0.5, r2 = 1.5 + 1 / 84, open = true);
    translate([52 / 21 + 0.1, -1.2, 0.6]) sphere(0.5);
}
