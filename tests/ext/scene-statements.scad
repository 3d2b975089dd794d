// scene-statements.scad - camera, light, background and material evaluate without geometry
// of their own; material() wraps its children like color() does.
// expect-echo: "scene"
camera(eye = [10, -10, 8], center = [0, 0, 0], fov = 30);
light(position = [20, -20, 30], color = "white");
light(direction = [1, 1, 1], color = [0.5, 0.5, 0.5], shadowless = true);
background([0.1, 0.2, 0.3]);
material(color = "red", phong = 0.5, phong_size = 40, reflection = 0.2) sphere(1);
echo("scene");
