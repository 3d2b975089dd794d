// grazing: a camera almost in the plane of a long box's top face and a floor plane to the
// horizon: rays graze the surfaces.
camera(eye = [0, -8, 0.501], center = [0, 0, 0.5], fov = 40);
light(position = [3, -5, 6]);
background([0.5, 0.6, 0.8]);
material(color = [0.7, 0.6, 0.5]) plane(n = [0, 0, 1], d = -0.3);
material(color = [0.6, 0.7, 0.8]) cube([4, 6, 1], center = true);
translate([0, 1, 1.2]) material(color = [0.8, 0.3, 0.3]) sphere(0.7);
