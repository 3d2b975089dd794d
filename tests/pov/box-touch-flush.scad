// box-touch-flush: an intersection of a union of two boxes with a third that only touches
// them, along a face, seen at a corner by the centre ray: a graze on the other operand's
// boundary is no volume and, as every sliver an intersection makes, is dropped.
// compare: -W 81 -H 61
camera(eye = [-6.396, 8.326, 3.195], center = [-0.52, -0.8, 0.33], fov = 51);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.8, 0.5, 0.2]) translate([-0.52, -0.8, 0.33]) rotate([45.5, -162.8, 6.7]) intersection() { union() { translate([-1.5, 0, -1.74]) cube([1.5, 1.45, 1.74]); translate([-1.5, -1.45, -1.74]) cube([1.5, 1.45, 1.74]); } translate([0, 0, 0]) cube([1.5, 1.45, 1.74]); }
