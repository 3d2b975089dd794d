// inside-camera: the camera and a light inside a room (a hollow box); objects inside.
camera(eye = [0, -3.5, 1], center = [0, 0, 0], fov = 70);
light(position = [1, -2, 2.5]);
material(color = [0.85, 0.85, 0.8]) difference() {
    cube(10, center = true);
    cube(9, center = true);
}
material(color = [0.8, 0.3, 0.2], phong = 0.5) sphere(1);
material(color = [0.2, 0.4, 0.8]) translate([2, 1, -4.5]) cylinder(h = 3, r = 0.6);
