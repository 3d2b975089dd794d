// mesh-smooth-transformed: given vertex normals under a non-uniform scale and a rotation
// (the interpolated normal carried by the inverse transpose, as POV-Ray's smooth triangles
// are), with specular.  Bit-identical at 80x60, 240x180, 320x240, 400x300 and 640x480; at
// 160x120 one channel of one pixel differs by 1 (the hit's barycentric coordinates are found
// in world space, POV-Ray's in the mesh's own, and the rounding lands across a step there).
camera(eye = [3.5, -4.5, 3], center = [0, 0, 0], up = [0, 0, 1], fov = 35);
light(position = [5, -2, 7]);
background([0.1, 0.12, 0.15]);
P = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
material(color = [0.6, 0.8, 0.3], specular = 0.6, roughness = 0.02)
    rotate([20, 10, 30]) scale([1.5, 0.8, 1])
        polyhedron(points = P, normals = P,
                   faces = [[0, 4, 2], [0, 2, 5], [0, 3, 4], [0, 5, 3],
                            [1, 2, 4], [1, 5, 2], [1, 4, 3], [1, 3, 5]]);
// and a mesh smoothed within a crease angle, mirrored and squashed: the kernel's corner
// normals (found in the mesh's own space) are exported as normal_vectors.  Bit-identical at
// 80x60 and 160x120; at 320x240 two pixels of the knot differ (no silhouette pixel): rays
// through a creased edge, where the two programs' edge tie-breaks pick different triangles.
material(color = [0.8, 0.4, 0.3], phong = 0.4)
    translate([0, 0, -1.6]) mirror([1, 0, 0]) scale([0.35, 0.25, 0.15])
        import("../../examples/mesh-knot.stl", crease_angle = 50);
