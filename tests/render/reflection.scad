// reflection: two mirror spheres facing each other over a reflecting floor (rays bounce until
// max_trace_level 5), and a matte sphere they reflect.
camera(eye = [2, -9, 3.5], center = [0, 0, 0.8], up = [0, 0, 1], fov = 40);
light(position = [-3, -6, 10]);
background([0.4, 0.5, 0.7]);
material(color = [0.5, 0.5, 0.5], reflection = 0.3) plane(n = [0, 0, 1], d = 0);
translate([-1.3, 0, 1]) material(color = [0.1, 0.1, 0.1], reflection = 0.8, phong = 0.5) sphere(1);
translate([1.3, 0, 1]) material(color = [0.6, 0.1, 0.1], reflection = 0.6) sphere(1);
translate([0, 2.5, 0.6]) material(color = [0.2, 0.7, 0.3]) sphere(0.6);
