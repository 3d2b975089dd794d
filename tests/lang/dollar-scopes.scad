// dollar-scopes.scad - $-variables looked up through every kind of scope between the use
// and the binding: functions, recursion, let, for, module arguments, children, hoisted
// assignments.  A lookup passes over the scopes that bind no $-name but $parent_modules
// (struct Env, dskip), so these must find exactly the binding OpenSCAD finds.
$a = 1;
function f() = $a;
function g(n) = n == 0 ? [$a, $b] : g(n - 1);
function h($a) = f();
module m() { echo("m", $a, f(), $b); children(); }
module n2($a = 5) { echo("n2", $a, f()); m() echo("child", $a, f()); }
module rec(k) { if (k > 0) { $b = k; rec(k - 1); } else echo("rec", $a, $b, f(), g(3)); }
module setter() { $a = 7; x = f(); echo("setter", x, $a); m(); }
module late() { echo("late-before", f()); $a = 9; }
module outer() { $b = 2; m(); inner(); }
module inner() { echo("inner", $b, g(0)); let($b = 3) echo("let", $b, g(0)); }
echo(f(), h(4), g(2));
m();
n2();
n2(6);
rec(5);
setter();
late();
outer();
for ($a = [10, 11]) m();
let ($a = 20) { echo("let-top", f()); m(); }
m($a = 30, $b = 31);
module kids() { $a = 40; children(); }
kids() m();
kids() { echo("kid", $a, f()); }
function fl() = let ($a = 50) f();
echo(fl(), [for ($a = [60, 61]) f()], f());
x = [for (i = [0:1]) let($a = i) f()];
echo(x);
