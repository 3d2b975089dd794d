// prim-ellipsoid: ellipsoid() with three semi-axes and one equal to a sphere.
camera(eye = [5, -8, 4], center = [0, 0, 0], fov = 35);
light(position = [6, -6, 9]);
background([0.2, 0.2, 0.2]);
material(color = [0.9, 0.7, 0.3], phong = 0.5) ellipsoid([2, 1, 0.6]);
translate([0, 2.5, 0]) material(color = [0.3, 0.6, 0.9]) ellipsoid(0.8);
