// prim-paraboloid: a capped paraboloid (a quadric clipped by its cap plane) and a wide one,
// seen from the side and from above into the cup's flat top.
camera(eye = [6, -7, 6], center = [0, 0, 1], fov = 35);
light(position = [4, -8, 12]);
background([0.3, 0.25, 0.2]);
material(color = [0.5, 0.9, 0.4]) paraboloid(r = 1, h = 2);
translate([2.5, 0.5, 0]) material(color = [0.9, 0.5, 0.4]) paraboloid(r = 1.2, h = 0.8);
