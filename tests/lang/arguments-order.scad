// arguments-order.scad - OpenSCAD 2021.01's binding of user calls: every default is evaluated
// on each call, given or not (its warnings repeat), a parameter named twice takes its last
// default, and the arguments bind in the call's order: a positional one over a named one
// silently, a named one over an earlier argument with a warning.
module m(a, b, c) echo(a = a, b = b, c = c);
m(b = 2, 1);
m(a = 5, 7);
m(1, b = 2, 3);
m(1, a = 2);
m(a = 1, a = 2);
m($fn = 1, $fn = 2);
function f(x, y) = [x, y];
echo(f(y = 1, 2), f(x = 1, 2), f(1, x = 2));
module d(a = echo("default a") 1, b = 2) echo(a = a, b = b);
d(9);
module t(a = 1, a = 2) echo(a = a);
t();
t(5);
t(1, 7);
function n(x, k = len(x)) = k;
echo(n([1, 2], 5), n([1, 2]));
