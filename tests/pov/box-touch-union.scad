// box-touch-union: two cubes side by side, the centre ray on the edge where the second's top
// meets the first's side: the solid entered there wins over the graze of the other.
// compare: -W 81 -H 61
camera(eye = [14, -14, 25], center = [10, 5, 10], fov = 40);
light(position = [20, -30, 40]);
background([0.2, 0.2, 0.25]);
material(color=[0.8,0.5,0.2]) union(){ translate([10,0,0]) cube(10); cube(10); }
