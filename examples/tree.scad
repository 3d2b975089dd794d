// tree.scad - a tree grown by module recursion.  branch() draws one limb (a cone frustum),
// then calls itself at the limb's tip for three thinner, shorter limbs, each turned a little
// more around the parent's axis; at depth 0 it grows a leaf instead.  Depth 6 gives
// 1 + 3 + ... + 3^5 = 364 limbs and 729 leaves.
//
//   qcsg render examples/tree.scad -o tree.png -W 640 -H 480
//   qcsg render examples/tree.scad -D depth=4 -D spread=45 -o young-tree.png

depth  = 6;         // levels of branching
spread = 32;        // angle between a limb and its children, degrees
shrink = 0.72;      // each level is this much shorter and thinner
bark   = [0.35, 0.22, 0.1];
leaf   = [0.2, 0.55, 0.12];

module branch(d, len, r) {
    if (d == 0) {
        material(color = leaf, phong = 0.2) scale([1, 1, 0.5]) sphere(len * 0.8);
    } else {
        material(color = bark, diffuse = 0.7) cylinder(h = len, r1 = r, r2 = r * shrink);
        translate([0, 0, len * 0.97])          // the children start just inside the tip
            for (k = [0 : 2])
                // Turn about the limb's axis (120 degrees apart, plus a twist per level so
                // that the tree does not look planar), then tilt away from it.
                rotate([0, 0, k * 120 + d * 47]) rotate([spread, 0, 0])
                    branch(d - 1, len * shrink, r * shrink);
    }
}

branch(depth, 10, 1.2);

material(color = [0.35, 0.5, 0.2], diffuse = 0.8) plane(n = [0, 0, 1], d = 0);   // the lawn

camera(eye = [40, -62, 22], center = [0, 0, 17], fov = 38);
light(position = [80, -60, 120], color = [1, 0.97, 0.9]);
light(position = [-80, -60, 40], color = [0.3, 0.33, 0.4], shadowless = true);
background([0.55, 0.72, 0.92]);
