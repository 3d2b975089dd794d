// prim-hyperboloid1: one-sheet hyperboloids, centred and standing on z = 0, clipped by
// their slabs.
camera(eye = [7, -9, 5], center = [0, 0, 0.5], fov = 35);
light(position = [5, -7, 10]);
background([0.2, 0.22, 0.28]);
material(color = [0.8, 0.6, 0.3]) hyperboloid(r = 0.6, c = 1, h = 3);
translate([2.6, 0, 0]) material(color = [0.3, 0.7, 0.6]) hyperboloid(r = 0.4, c = 0.5, h = 2, center = false);
