// bbox-faces-csg: as bbox-faces.scad, an orthographic view straight along y with pixel
// centres on faces of bounding boxes, here of CSG objects: a box with a ball cut out, whose
// box is the box's, and a cylinder intersected with a ball, whose box is the cylinder's
// clipped by the ball's.  POV-Ray tests a top-level CSG object against that box in single
// precision before its operands (csg/world.c pov_csg_box), and a ray with no x direction on
// an x face of it misses the object: the box's left column and the cylinder's right one.
// (The cylinder's ends lie off the rows of pixel centres: a ray along a closed cylinder's
// end plane is inside it by qcsg's intervals and outside by POV-Ray's test of points,
// which keeps EPSILON inside the caps.)
// compare: -W 203 -H 147
camera(eye = [0, -10, 0], center = [0, 0, 0], up = [0, 0, 1], projection = "orthographic", height = 7);
light(position = [5, -8, 9]);
background([0.9, 0.9, 0.85]);
material(color = [0.4, 0.5, 0.9]) difference() {
    translate([-3, -1, -1]) cube([2, 2, 2]);
    translate([-2, -0.5, 0]) sphere(0.8);
}
material(color = [0.9, 0.6, 0.3]) intersection() {
    translate([2, 0, 0]) cylinder(h = 2.1, r = 1, center = true);
    translate([2, 0, 0]) sphere(1.3);
}
