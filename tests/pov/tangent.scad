// tangent: spheres touching each other and a floor at single points, a cylinder tangent to
// a box face, seen edge-on so rays pass by the touching points.
camera(eye = [0, -9, 1], center = [0, 0, 1], fov = 35);
light(position = [-4, -6, 8]);
background([0.2, 0.25, 0.3]);
material(color = [0.7, 0.7, 0.7]) plane(n = [0, 0, 1], d = 0);
translate([-1, 0, 1]) material(color = [0.9, 0.3, 0.3]) sphere(1);
translate([1, 0, 1]) material(color = [0.3, 0.3, 0.9]) sphere(1);
translate([0, 0, 2.5]) material(color = [0.3, 0.9, 0.3]) sphere(0.5);
