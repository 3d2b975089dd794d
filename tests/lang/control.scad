// control.scad - the control statements (reference section 12) and the tree they leave:
// for over ranges, vectors, strings, a scalar and undef, with several variables (first
// outermost); intersection_for (its iterations' children flattened into one
// intersection); if / else if / else, a false if without else (no node); let() with
// sequential bindings; echo() and assert() as statements and as modules with children.
for (i = [0:2]) translate([i, 0, 0]) cube(1);
for (v = [[1, 2], [3, 4]]) translate(v) sphere(1);
for (c = "ab") echo(c = c);
for (x = 5) echo(x = x);
for (u = undef) echo("never");
for (i = [1:2], j = [10, 20]) echo(i = i, j = j);
for (i = [1:2]) for (j = [0:i]) echo(ij = [i, j]);
for (i = [0:1]) { a = i * 10; echo(a = a); cube(a + 1); }
for () cube(7);
intersection_for (i = [0:2]) rotate([0, 0, i * 30]) cube(10, center = true);
intersection_for (i = [1:2]) { cube(i); sphere(i); }
intersection_for (i = [1:3]) if (i != 2) cube(i);
intersection_for (i = [1:2], j = [3:4]) translate([i, j, 0]) cube(1);
intersection_for (i = [1:2]) {}
for (n = [0:3])
    if (n == 0) echo("zero");
    else if (n == 1) echo("one");
    else if (n == 2) cube(2);
    else echo("many");
if (true) cube(1); else cube(2);
if (false) cube(3); else cube(4);
if (0) cube(5);
if ([]) cube(6); else if ("") cube(7); else { cube(8); sphere(8); }
let (a = 2, b = a * 3) { echo(a = a, b = b); cube(b); }
let (c = 1) let (c = c + 1) echo(c = c);
echo("statement", 1, [2], s = "named");
echo();
echo("with children") { cube(9); sphere(9); }
echo("one child") cube(10);
assert(true, "fine") cube(11);
assert(1 + 1 == 2);
for (i = [0:1]) echo(i) cube(i + 1);
if (true) let (k = 3) for (i = [1:k]) if (i % 2) echo(odd = i);
union() { for (i = [0:1]) cube(i + 1); sphere(); }
difference() { cube(10); for (i = [0:1]) translate([i * 5, 0, 0]) cylinder(h = 20, r = 1); }
