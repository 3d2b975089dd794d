// overwritten-assignments.scad - each overwritten assignment is reported in source order,
// naming the line of the assignment it replaces (the last one, not the first).
a = 1;
a = 2;
a = 3; b = 0; b = 1;
module m() { c = 1; c = 2; }
d = 1;
d = 2;
echo(a, b, d);
