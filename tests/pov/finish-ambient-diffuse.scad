// finish-ambient-diffuse: ambient, diffuse and brilliance (including diffuse 0 and a
// brilliance below 1).
camera(eye = [0, -10, 3], center = [0, 0, 0], fov = 35);
light(position = [-5, -8, 8]);
background([0.2, 0.2, 0.2]);
translate([-3, 0, 0]) material(color = [0.8, 0.5, 0.5], ambient = 0.5, diffuse = 0) sphere(0.9);
translate([-1, 0, 0]) material(color = [0.5, 0.8, 0.5], ambient = 0, diffuse = 1) sphere(0.9);
translate([1, 0, 0]) material(color = [0.5, 0.5, 0.8], brilliance = 5) sphere(0.9);
translate([3, 0, 0]) material(color = [0.8, 0.8, 0.5], brilliance = 0.4, diffuse = 0.8) sphere(0.9);
