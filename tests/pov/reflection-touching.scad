// reflection-touching: a mirror post standing on a board of two touching tiles, seen through
// an orthographic view 0.002 units high centred on the post's foot, so that many rows see
// points of the post less than 1e-4 above the board.  A ray reflected there goes down into
// the tile under it within the nearest accepted hit (1e-4), so it starts inside that tile;
// POV-Ray's union gives each tile its own surfaces, and the ray meets the face the tiles
// share at x = 0 before the tile's bottom.  The kernel's first hit does the same for a ray
// starting inside a top-level solid (csg_world_first_hit); merging the tiles skipped that
// face (examples/chess.scad had two such pixels at 640x480).
camera(eye = [0.12, -10, 5], center = [0.12, -0.15199, 0], projection = "orthographic", height = 0.002);
light(position = [-3, -6, 8]);
background([0.1, 0.1, 0.12]);
material(color = [0.75, 0.72, 0.62], reflection = 0.3) translate([-1, -1, -0.6]) cube([1, 2, 0.6]);
material(color = [0.25, 0.15, 0.08], reflection = 0.3) translate([0, -1, -0.6]) cube([1, 2, 0.6]);
material(color = [0.9, 0.85, 0.7], reflection = 0.6) translate([0.25, 0, 0]) cylinder(h = 1, r = 0.2);
