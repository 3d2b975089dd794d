// nonfinite-scene.scad - a light, a background or a colour that is not finite falls back to
// its default with a located warning, so the render and the POV-Ray export agree (the
// export wrote `nan` into the SDL, which POV-Ray refused).  color() keeps OpenSCAD's value
// for the tree, but a non-finite colour draws as the default colour.
// expect-warning: 11:18: light(position/direction=...) must be finite numbers; using the default
// expect-warning: 12:38: light(color=...) must be finite numbers; using the default
// expect-warning: 12:69: light(fade_distance=...) must be finite numbers; using the default
// expect-warning: 13:1: color() expects numbers between 0.0 and 1.0. Value of inf is out of range
// expect-warning: 13:1: background() must be finite numbers; using the default
// expect-warning: 15:24: color() expects numbers between 0.0 and 1.0. Value of inf is out of range
light(position = [0 / 0, 0, 0]);
light(position = [3, -4, 5], color = [0 / 0, 1, 1], fade_distance = 1 / 0, fade_power = 2);
background([1 / 0, 0, 0]);
color([0 / 0, 1, 1]) sphere(1);
translate([2.5, 0, 0]) color([1e39, 0.5, 0.5]) sphere(1);
