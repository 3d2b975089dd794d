// camera-gimbal: OpenSCAD's 7-value --camera (translate, rotate, distance) on a scene
// without camera(), with its own light.
// compare: --camera=0,0,0,60,0,30,14
light(position = [10, -10, 20]);
background([0.2, 0.2, 0.2]);
material(color = [0.8, 0.5, 0.3]) cube([3, 2, 1], center = true);
material(color = [0.3, 0.6, 0.8]) translate([0, 0, 1]) sphere(0.8);
