// prim-plane: half-spaces: a floor with a non-unit normal (d/|n| in POV-Ray), a tilted
// wall, and a sphere cut by a plane.
camera(eye = [2, -12, 4], center = [0, 0, 1], fov = 40);
light(position = [-5, -6, 10]);
background([0.5, 0.6, 0.8]);
material(color = [0.7, 0.7, 0.6]) plane(n = [0, 0, 2], d = -1);
material(color = [0.6, 0.7, 0.8]) plane(n = [-0.3, -1, 0], d = -6);
translate([0, 0, 1]) material(color = [0.8, 0.2, 0.2]) intersection() {
    sphere(1.2);
    plane(n = [1, -1, 1], d = 0.5);
}
