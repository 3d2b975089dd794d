// reflection-level2: the mirrors of reflection-depths with max_trace_level 2: one bounce.
// compare: --max-trace-level 2
camera(eye = [2, -9, 3], center = [0, 0, 1], fov = 40);
light(position = [-3, -6, 10]);
background([0.4, 0.5, 0.7]);
material(color = [0.4, 0.4, 0.4], reflection = 0.4) plane(n = [0, 0, 1], d = 0);
translate([-1.6, 0, 1.2]) material(color = [0.05, 0.05, 0.05], reflection = 0.9) cube([0.2, 4, 2.4], center = true);
translate([1.6, 0, 1.2]) material(color = [0.1, 0.05, 0.05], reflection = 0.85) cube([0.2, 4, 2.4], center = true);
translate([0, 0.5, 0.6]) material(color = [0.2, 0.7, 0.3]) sphere(0.6);
