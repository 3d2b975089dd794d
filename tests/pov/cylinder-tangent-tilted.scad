// cylinder-tangent-tilted: as cylinder-tangent.scad, for cylinders tilted off the world's
// axes (the general quadric test, re-based at its box's middle) seen side-on, moved along
// the picture's horizontal h by whole pixels; the second lies inside a difference, so its
// tangent rays meet a cutter too.
// compare: -W 203 -H 147
u = [0, -sin(20), cos(20)];
h = [0, cos(20), sin(20)];
camera(eye = [10, 0, 0], center = [0, 0, 0], up = u, projection = "orthographic", height = 3.5);
light(position = [8, -3, 9]);
background([0.9, 0.9, 0.85]);
material(color = [0.4, 0.5, 0.9]) translate(-0.5 * h) rotate([20, 0, 0]) cylinder(h = 4, r = 1, center = true);
material(color = [0.9, 0.6, 0.3])
    difference() {
        translate(1.5 * h) rotate([20, 0, 0]) cylinder(h = 3, r = 1, center = true);
        translate(1.5 * h + [0.5, 0, 0]) sphere(0.9);
    }
