// prim-hyperboloid2: a two-sheet hyperboloid (two bowls) in its slab, and one on z = 0.
camera(eye = [6, -9, 4], center = [0, 0, 0], fov = 40);
light(position = [-4, -8, 9]);
background([0.25, 0.25, 0.3]);
material(color = [0.9, 0.3, 0.3]) hyperboloid(r = 0.7, c = 0.6, h = 3, sheets = 2);
translate([2.5, 0, -1.5]) material(color = [0.3, 0.3, 0.9]) hyperboloid(r = 0.5, c = 0.4, h = 2.5, sheets = 2, center = false);
