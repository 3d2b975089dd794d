// mirrors.scad - a hall of mirrors: two parallel mirrors face each other with a few objects
// between them, so each reflection holds another reflection, and so on.  How many levels the
// renderer follows is POV-Ray's max_trace_level (default 5): raise it to see deeper.
//
//   qcsg render examples/mirrors.scad -o mirrors.png -W 640 -H 480
//   qcsg render examples/mirrors.scad -o deep.png --max-trace-level 12

gap    = 20;        // distance between the two mirrors
mirror_w = 36;      // width of each mirror
mirror_h = 16;      // height of each mirror
silver = 0.85;      // how much of the light a mirror reflects

// One mirror: a thin slab with a reflective face, in a dark frame.
module mirror_panel() {
    material(color = [0.05, 0.05, 0.06], diffuse = 0.1, reflection = silver,
             specular = 0.8, roughness = 0.005)
        cube([mirror_w, 0.4, mirror_h], center = true);
    material(color = [0.25, 0.15, 0.08], diffuse = 0.7)
        difference() {
            cube([mirror_w + 2, 1, mirror_h + 2], center = true);
            cube([mirror_w, 2, mirror_h], center = true);
        }
}

for (s = [-1, 1]) translate([0, s * gap / 2, mirror_h / 2 + 0.5]) mirror_panel();

// Between the mirrors: a red ball, a golden cone and a blue cylinder.
translate([-4, 1, 2.5]) material(color = [0.85, 0.08, 0.05], phong = 0.8, phong_size = 80)
    sphere(2.5);
translate([4, -2, 0]) material(color = [0.9, 0.65, 0.1], specular = 0.6, metallic = 0.8)
    cone(h = 6, r = 2);
translate([1, 4, 0]) material(color = [0.1, 0.3, 0.85], phong = 0.6) cylinder(h = 3, r = 1.5);

// A chequered floor, so the repeated reflections are easy to count.
for (i = [-9 : 8], j = [-5 : 4])
    translate([i * 2, j * 2, -0.5])
        material(color = (i + j) % 2 == 0 ? [0.85, 0.85, 0.82] : [0.15, 0.15, 0.17],
                 diffuse = 0.7)
            cube([2, 2, 0.5]);

// The camera stands between the mirrors, near one, and looks across at the other at a slant,
// so that the images of images recede into the distance.
camera(eye = [-18, -9, 11], center = [5, 10, 5], fov = 54);
light(position = [-10, -2, 40]);
light(position = [-30, 0, 10], color = [0.3, 0.3, 0.3], shadowless = true);
background([0.1, 0.1, 0.12]);
