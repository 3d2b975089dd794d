// bbox-faces-one: a lone cone seen orthographically straight along y, its silhouettes on
// the pixel centres (a pixel is 1/42 unit, the side slopes a pixel per row), its base on a
// row of them, and the base's rim on its bounding box's x faces: as bbox-faces.scad, but
// with one object and a light POV-Ray builds no bounding tree and tests the cone's own
// single-precision box (csg/povframe.c prim_pov_object_bbox) from its list of objects.
// compare: -W 203 -H 147
camera(eye = [0, -10, 0], center = [0, 0, 0], up = [0, 0, 1], projection = "orthographic", height = 3.5);
light(position = [5, -8, 9]);
background([0.9, 0.9, 0.85]);
material(color = [0.4, 0.5, 0.9]) cylinder(h = 2, r1 = 2, r2 = 0, center = true);
