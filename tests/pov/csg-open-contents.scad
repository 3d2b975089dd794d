// csg-open-contents: solids inside open cylinders and cones, seen through their open ends.
// POV-Ray's top level is a union, each object with its own surfaces, so a ball in a tube
// shows; merging the top level's solids would swallow it, since the tube's volume holds it
// and its caps are no surfaces.  (One tube stands among many spheres, so the BVH's path
// keeps the tube apart too.)
camera(eye = [0, -6, 9], center = [0, 0, 0], fov = 40);
light(position = [2, -4, 12]);
background([0.1, 0.1, 0.2]);
material(color = [0.8, 0.6, 0.3]) cylinder(h = 2, r = 1, center = true, open = true);
material(color = [0.3, 0.6, 0.9]) sphere(0.5);
translate([2.6, 0, 0]) {
    material(color = [0.5, 0.8, 0.4]) cylinder(h = 2, r1 = 1.2, r2 = 0.9, center = true, open = true);
    material(color = [0.9, 0.3, 0.3]) cube(0.8, center = true);
}
for (i = [0:9]) translate([-3, -2 + i * 0.5, -0.5]) sphere(0.2);
