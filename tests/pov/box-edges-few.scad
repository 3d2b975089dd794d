// box-edges-few: box-edges with one box and a light, too few for POV-Ray's bounding
// tree: its edge rays are then decided by the box test alone (no single-precision bounds).
// compare: -W 81 -H 61
camera(eye = [6, -8, 5], center = [0, 0, 0.5], fov = 35);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) cube([2, 1, 1.5]);
