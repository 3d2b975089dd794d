// reflection-level12: mirror spheres with max_trace_level 12, past the adc_bailout cut.
// compare: --max-trace-level 12
camera(eye = [0, -7, 2], center = [0, 0, 1], fov = 45);
light(position = [3, -5, 8]);
background([0.3, 0.4, 0.6]);
material(color = [0.5, 0.5, 0.5], reflection = 0.2) plane(n = [0, 0, 1], d = 0);
translate([-1.05, 0, 1]) material(color = [0.02, 0.02, 0.02], reflection = 0.95, specular = 0.5) sphere(1);
translate([1.05, 0, 1]) material(color = [0.02, 0.02, 0.05], reflection = 0.95) sphere(1);
translate([0, 1.5, 2.3]) material(color = [0.9, 0.3, 0.1]) sphere(0.4);
