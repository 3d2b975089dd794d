// transform-nonuniform: non-uniform scales, a shear multmatrix and rotations about
// arbitrary axes, nested, on every kind of primitive.
camera(eye = [7, -9, 6], center = [0, 0, 0.5], fov = 38);
light(position = [-4, -10, 12]);
background([0.6, 0.65, 0.7]);
translate([-2, 0, 0.5]) scale([1.5, 0.5, 0.8]) rotate([20, 30, 40]) material(color = [0.8, 0.3, 0.3]) cylinder(h = 2, r1 = 1, r2 = 0.4, center = true);
multmatrix([[1, 0.5, 0, 1], [0, 1, 0.3, -1], [0.2, 0, 1, 0], [0, 0, 0, 1]]) material(color = [0.3, 0.8, 0.3]) cube(1.2);
translate([0, 2, 1]) rotate(a = 35, v = [1, 1, 0]) scale([2, 1, 0.5]) material(color = [0.9, 0.8, 0.2]) sphere(0.7);
translate([2, -1, 0]) scale([0.5, 1, 2]) material(color = [0.3, 0.3, 0.9]) paraboloid(r = 0.8, h = 0.8);
