// echo-assert.scad - echo() and assert() in all three forms: statements, modules with
// children, and expression prefixes (echo prints and yields its body; assert yields its
// body when the condition holds); echo's formatting of every type and of named arguments,
// and the order of echoes made while top-level assignments are evaluated.
echo("before");
x = echo("side") 3;
echo(x = x);
y = echo("a", 1) echo("b") [x, 2];
echo(y);
z = assert(x == 3) x + 1;
echo(z);
w = assert(true, "m") echo(w = "inner") 7;
e = echo();
echo(e = e);
echo(echo("nested") 5);
function f(n) = echo(str("f ", n)) n <= 0 ? 0 : f(n - 1);
echo(f(2));
echo(a = 1, 2, b = [3], c = undef, d = "s", f = function(x) x);
echo(undef, true, false, 1/0, [], [[]], "", [0:1]);
echo("x\ty", "q\"q", "b\\s");
v = [for (i = [0:2]) echo(i = i) i];
echo(v = v);
module m() { echo(in_m = 1); children(); }
m() echo(child = 1);
assert(true);
assert(1, "ok");
assert("nonempty");
assert([0]);
g = function(n) assert(n > 0, "pos") n;
echo(g(1));
echo(str("end"), len(str(echo("in str") "x")));
assert(true, "m", 3);
assert(condition = true, message = "named");
assert(message = "m", true);
assert(true, echo("message evaluated") "m");
echo(x = assert(1 == 1, "no") 2, y = assert(message = "mm", condition = 1) 3);
