// insolid: the camera and a light inside a solid ellipsoid: qcsg warns and shows the solid
// from within (the surface seen from inside, normals facing the viewer), as POV-Ray does.
camera(eye = [0, -2, 0.5], center = [1, 0, 0], up = [0, 0, 1], fov = 70);
light(position = [0.5, -1, 1]);
material(color = [0.4, 0.8, 0.6], phong = 0.5) scale([6, 4, 3]) sphere(1);
