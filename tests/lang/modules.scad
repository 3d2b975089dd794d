// modules.scad - user modules: definitions with defaults, positional and named arguments,
// children(), children(i), children([i, j]), children(range) and every bad index (with
// OpenSCAD's warnings), $children, nested calls passing children on, the scopes children
// see (their own, not the module's), recursion, and children given to primitives.  The
// .csg oracle checks the groups OpenSCAD makes for each form.
module box(s = 1, c = false) cube(s, center = c);
box();
box(2, true);
box(c = true, s = [1, 2, 3]);
module two() { children(0); children(1); }
two() { sphere(1); cube(2); }
module all() children();
all() { sphere(2); cube(3); cylinder(); }
module count() echo(n = $children);
count();
count() cube();
count() { cube(); sphere(); }
count() { }
count() for (i = [0:3]) cube();
module pick(i) children(i);
pick(1) { cube(1); cube(2); cube(3); }
pick([0, 2]) { cube(1); cube(2); cube(3); }
pick([2:-1:0]) { cube(1); cube(2); cube(3); }
pick(5) { cube(1); cube(2); }
pick(-1) { cube(1); }
pick("a") { cube(1); }
pick([0, "x", 7]) { cube(1); }
pick(undef) { cube(1); }
pick(1.5) { cube(1); cube(2); cube(3); }
pick(true) { cube(1); cube(2); }
pick([0:0.5:1]) { cube(1); cube(2); }
module wrap() { echo(outer = $children); inner() children(); }
module inner() echo(inner = $children) children();
wrap() { cube(1); cube(2); }
children();
module nested() { children(); }
nested() nested() nested() sphere(5);
module mc() { x = 5; children(); }
mc() echo(x_seen = x);
xx = 1;
module mc2() { xx = 5; children(); }
mc2() echo(xx_seen = xx);
module dollar() { $d = 5; children(); }
dollar() echo(d_seen = $d);
module unused() echo("no children call");
unused() echo("never");
module m_empty() {}
m_empty();
m_empty() cube();
cube() sphere();
sphere(1) { cube(); cube(); }
module rec(n) if (n > 0) { cube(n); rec(n - 1); }
rec(3);
module kids_twice() { children(); children(); }
kids_twice() echo("kid");
module args(a, b) echo(a = a, b = b);
args(1, 2, 3);
args(c = 1);
args(b = 1, a = 2);
module assigns_in_children() children();
assigns_in_children() { q = 7; echo(q = q); cube(q); }
module pick2() children(0, 1);
pick([5]) cube(1);
pick([]) cube(1);
pick([0:20000]) cube(1);
pick([[0]]) cube(1);
pick(-0.5) cube(1);
pick(1e10) cube(1);
pick(0/0) cube(1);
pick([-1, 1/0]) cube(1);
pick2() { cube(1); cube(2); }
pick(0) { }
module pp() children(index = 0);
pp() cube(3);
module count2() { echo(c2 = $children); children(1); }
count2() { *cube(1); cube(2); sphere(3); }
count2() *cube(1);
module modkids() { %children(0); #children(); !children(0); }
modkids() cube(1);
