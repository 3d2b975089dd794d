// lens.scad - a biconvex lens: the intersection of two spheres, polished to a mirror finish,
// standing in a ring mount among coloured balls that it reflects.  (qcsg follows POV-Ray's
// reflection; transparency and refraction are not modelled, so this lens is a curved mirror.)
//
//   qcsg render examples/lens.scad -o lens.png -W 640 -H 480
//   qcsg render examples/lens.scad -D R=12 -o lens-flat.png     (flatter lens: larger spheres)

D = 10;             // lens diameter
R = 7;              // radius of each spherical face (R > D/2; smaller R: thicker lens)
h = 7;              // height of the lens centre above the table

// Two spheres of radius R whose centres sit on the lens axis (here the Y axis), each offset so
// that the spheres cross on a circle of diameter D: their overlap is the lens.
off = sqrt(R * R - (D / 2) * (D / 2));
module lens() {
    intersection() {
        translate([0, off, 0]) sphere(R);
        translate([0, -off, 0]) sphere(R);
    }
}

translate([0, 0, h]) {
    material(color = [0.1, 0.14, 0.2], diffuse = 0.3, phong = 1, phong_size = 200,
             reflection = 0.7)
        lens();
    // The mount: a ring around the lens's edge (a tube), and a post to the foot.
    material(color = [0.25, 0.25, 0.27], specular = 0.6, roughness = 0.01, metallic = 1)
        union() {
            rotate([90, 0, 0]) difference() {
                cylinder(h = 1.2, r = D / 2 + 0.6, center = true);
                cylinder(h = 2, r = D / 2 - 0.3, center = true);
            }
            translate([0, 0, -h]) cylinder(h = h - D / 2 - 0.3, r = 0.5);
            translate([0, 0, -h]) cylinder(h = 0.6, r = 3);
        }
}

// Balls on the camera's side of the lens, so that they show in its mirror.
balls = [[[-10, -8, 1.5], 1.5, [0.85, 0.1, 0.05]], [[4, -12, 1.5], 1.5, [0.1, 0.5, 0.9]],
         [[-2, -9, 1.2], 1.2, [0.9, 0.7, 0.05]], [[12, -2, 2], 2, [0.2, 0.7, 0.2]],
         [[-13, 6, 2.5], 2.5, [0.6, 0.2, 0.7]]];
for (b = balls)
    translate(b[0]) material(color = b[2], phong = 0.7, phong_size = 60) sphere(b[1]);

// A floor of large tiles, also seen in the lens.
for (i = [-4 : 3], j = [-4 : 3])
    translate([i * 6, j * 6, -1])
        material(color = (i + j) % 2 == 0 ? [0.8, 0.8, 0.8] : [0.3, 0.32, 0.35], diffuse = 0.7)
            cube([6, 6, 1]);

camera(eye = [24, -30, 13], center = [0, 0, 5], fov = 30);
light(position = [-30, -40, 50]);
light(position = [30, -30, 20], color = [0.3, 0.3, 0.3], shadowless = true);
background([0.55, 0.65, 0.8]);
