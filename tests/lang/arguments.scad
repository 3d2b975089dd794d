// arguments.scad - binding arguments to parameters for functions, literals and modules:
// defaults are evaluated in the defining scope (they do not see the other parameters) with
// $-variables from the caller (not from the call's own $-arguments), a repeated argument
// warns and the last wins, let() keeps the first of a repeated name with a warning.
a = 100;
function ff(a = 1, b = a + 1) = [a, b];
echo(ff(), ff(5), ff(b = 0));
g = function(a = 1, b = a + 1) [a, b];
echo(g(), g(7));
module mm(a = 1, b = a + 1) echo(a, b);
mm();
module outer(a = 50) {
  module inner(c = a) echo(c = c);
  inner();
  function h(d = a) = d;
  echo(h());
}
outer();
outer(60);
echo(ff(1, a = 2));
echo(ff(a = 1, a = 2));
mm(a = 3, a = 4);
echo(let (s = 1, s = s + 1) s, let (t = 1, u = t, t = 5) [t, u]);
echo([for (i = [1:2], i = [5:6]) i]);
echo([let (s = 1, s = 2) s]);
module lm() let (s = 1, s = 2) echo(s);
lm();
module un(x) echo(x);
un(1, 2);
un(y = 1);
un(x = 1, $q = 2);
echo(ff(1, 2, 3));
echo(ff(c = 1));
echo(g(1, 2, 3), g(z = 2));
module m3(x = $foo) echo(x = x, foo = $foo);
m3($foo = 5);
module n() { $foo = 7; m3(); }
n();
$foo = 1;
m3();
function f3(x = $bar) = [x, $bar];
echo(f3($bar = 3));
function g3() = let($bar = 4) f3();
echo(g3());
module k(p = $children) echo(p = p, c = $children);
k() { cube(); cube(); }
cube(size = 1, size = 2);
sphere(r = 1, $fn = 3, $fn = 4);
translate([1, 0, 0], v = [2, 0, 0]) cube();
color(c = "red", "blue") cube();
