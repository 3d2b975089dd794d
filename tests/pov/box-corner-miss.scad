// box-corner-miss: the centre ray runs exactly through a corner of a rotated box, whose exit
// on one axis comes before its entry on an earlier one: POV-Ray's box test calls that a miss
// at once, where taking the axes to the end would leave a touch.
// compare: -W 81 -H 61
camera(eye = [7.714, 4.94, 6.167], center = [-0.7, 0.23, -0.66], fov = 51);
light(position = [5, -6, 10]);
background([0.2, 0.2, 0.25]);
material(color = [0.34, 0.53, 0.76]) translate([-0.7, 0.23, -0.66]) rotate([-25.5, 29.3, 80.7]) cube([1.92, 1.11, 1.3]);
