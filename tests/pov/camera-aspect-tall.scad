// camera-aspect-tall: a tall 1:2 image with a wide field of view, looking up a tower.
// compare: -W 40 -H 80
camera(eye = [3, -4, 0.5], center = [0, 0, 3], fov = 70);
light(position = [5, -5, 10]);
background([0.6, 0.7, 0.9]);
material(color = [0.8, 0.7, 0.5]) hyperboloid(r = 0.8, c = 2, h = 6, center = false);
