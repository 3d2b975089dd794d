// inside-overlap: the camera inside a solid that holds others.  POV-Ray's top level is a
// union, each solid with its own surfaces, so the eye sees the solids inside the one it is
// in, and a mirror ball among them reflects them; the kernel's first hit takes each
// top-level solid's own surfaces for a ray that starts inside one (csg_world_first_hit).
// Merging the top level would show only the big sphere's inside.
camera(eye = [0, 0, 0], center = [1, 0, 0], fov = 60);
light(position = [0.5, 0.5, 0.5]);
material(color = [0.8, 0.8, 0.8]) sphere(5);
material(color = [0.8, 0.2, 0.2], reflection = 0.4) translate([3, 0.4, 0.3]) sphere(1);
// two boxes side by side, touching at x = 3.5, below the ball
material(color = [0.2, 0.4, 0.9]) translate([2.5, -1.8, -1.2]) cube([1, 1.2, 0.8]);
material(color = [0.3, 0.8, 0.3]) translate([3.5, -1.8, -1.2]) cube([1, 1.2, 0.8]);
