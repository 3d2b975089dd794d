// inside: the camera and a light inside a hollow sphere (a difference): the cavity's wall is
// the subtracted sphere's surface, shaded two-sided; a union of a cube and a cone stands in
// the room.
camera(eye = [0, -6, 1], center = [0, 0, 0], up = [0, 0, 1], fov = 60);
light(position = [2, -3, 4]);
material(color = [0.8, 0.8, 0.9])
    difference() {
        sphere(8);
        sphere(7.5);
    }
material(color = [0.9, 0.4, 0.1], specular = 0.3)
    union() {
        cube([2, 2, 2], center = true);
        translate([0, 0, 1]) cylinder(h = 1.5, r1 = 1.2, r2 = 0);
    }
