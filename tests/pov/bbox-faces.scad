// bbox-faces: an orthographic view straight along y whose pixel centres fall exactly on
// the silhouettes of a cylinder and a frustum standing on z, which are faces of their
// bounding boxes, and on their ends' planes.  POV-Ray tests each of its top-level objects
// (boxes, spheres, planes and polynomials aside) against its own single-precision bounding
// box first; a ray with no x direction whose origin lies on an x face of that box meets
// 0 * inf = NaN there and misses the object.  qcsg makes the same test for cylinders and
// cones that are POV-Ray's objects (csg/povframe.c prim_pov_object_bbox); without it the cylinder's
// left silhouette column differs.  Three objects and a light: POV-Ray builds its bounding
// tree (bbox-faces-one.scad has a lone cone, without it).
// compare: -W 203 -H 147
camera(eye = [0, -10, 0], center = [0, 0, 0], up = [0, 0, 1], projection = "orthographic", height = 7);
light(position = [5, -8, 9]);
background([0.9, 0.9, 0.85]);
material(color = [0.4, 0.5, 0.9]) translate([-2, 0, 0]) cylinder(h = 2, r = 1, center = true);
material(color = [0.9, 0.6, 0.3]) translate([2, 0, 0]) cylinder(h = 2, r1 = 1, r2 = 0.5, center = true);
material(color = [0.5, 0.8, 0.4]) translate([0, 0, -2.5]) cylinder(h = 1, r1 = 0.5, r2 = 1);
