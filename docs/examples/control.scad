for (x = [0, 10], y = [0 : 5 : 5])       // nested: x outermost
    translate([x, y, 0]) cube(2);
for (p = [[0, 0, 20], [5, 5, 20]]) translate(p) sphere(1);   // over a vector
for (c = "ab") echo(c);                  // over the characters of a string
intersection_for (a = [0, 45])           // the intersection of all iterations
    rotate(a) cube(4, center = true);
n = 3;
if (n > 2) sphere(n); else if (n > 0) cube(n); else echo("nothing");
let (r = 2, h = 3 * r) cylinder(h = h, r = r);
echo("a note") cube(1);                  // prints, and keeps its children
assert(n > 0, "n must be positive");     // stops the run (exit 65) if false
