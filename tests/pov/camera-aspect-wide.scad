// camera-aspect-wide: a wide 3:1 image; right = aspect x up in the exported camera.
// compare: -W 120 -H 40
camera(eye = [0, -12, 3], center = [0, 0, 0.5], fov = 20);
light(position = [-5, -8, 9]);
background([0.2, 0.3, 0.4]);
for (i = [-3 : 3]) translate([i * 1.3, 0, 0]) material(color = [0.5 + i * 0.1, 0.5, 0.6 - i * 0.1]) sphere(0.55);
