// csg-intersection: the intersection of a sphere, a cube and a cylinder.
camera(eye = [5, -6, 4], center = [0, 0, 0], fov = 35);
light(position = [6, -8, 10]);
background([0.3, 0.3, 0.35]);
material(color = [0.6, 0.8, 0.3], phong = 0.3) intersection() {
    sphere(1.4);
    cube(2, center = true);
    rotate([0, 90, 0]) cylinder(h = 4, r = 0.9, center = true);
}
