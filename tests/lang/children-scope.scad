// children-scope.scad - $children is scoped by where the code is written (OpenSCAD 2021.01):
// a child block sees the count of the module it is written in, a function defined at the
// top level sees none; $fn and other $-variables stay dynamic.  A parameter or argument
// named $children or $parent_modules keeps its value.
module inner() { echo(b = $children); children(); }
module outer() { inner() { echo(a = $children); cube(1); } }
outer() { cube(1); cube(1); cube(1); }
module m() { $fn = 10; $x = 5; children(); }
m() echo(fn = $fn, x = $x, c = $children);
module o() { $y = 1; m() echo(y = $y, c = $children, x = $x); }
o() { cube(); cube(); }
module q() { m() { v = $children; echo(v = v); } }
q() cube();
function f() = $children;
module n() { function g() = $children; echo(f = f(), g = g(), l = let (z = 1) $children,
                                            w = [for (i = [0 : 0]) $children]); }
n() { cube(); cube(); }
module p($children = 7) echo(p = $children);
p();
p(5);
module r() echo(r = $children, rp = $parent_modules);
r($children = 5, $parent_modules = 9);
module s($parent_modules = 4) echo(s = $parent_modules);
s();
module pm() { echo(mpm = $parent_modules); children(); }
module po() pm() echo(pm = $parent_modules);
po();
