// A module body assigning a literal to one of its parameters: OpenSCAD warns at every
// call, placed at the module, in assignment order; not for an expression or in a function.
module m(c, d) { d = 1; c = 2; echo(c, d); }
m(1); m(2);
module n(a, b, c, e, f) { a = [0:2]; b = -(1); c = !true; e = (1); f = -x; echo(a, b, c, e, f); }
n();
function g(a) = let(a = 1) a;
echo(g(5));
module k(a) { a = [1, x]; echo(a); }
k();
module l(a) { a = [for (i = [0:1]) i]; b = 4; echo(a); }
l();
module m2(c, d = 2) { c = 5; d = [1, 2]; e = 3; echo(c, d); }
m2(1);
module n2(c) { c = c + 1; echo(c); }
n2(1);
module o(c) { c = "s"; c = 6; echo(c); }
o(1);
module p(c) { if (true) { c = 7; echo(c); } }
p(1);
module q(c) { c = -1; echo(c); }
q(1);
module r(c) { c = true; echo(c); }
r(1);
module s(c) { c = undef; echo(c); }
s(1);
module t(c) { c = [1, [2, 3]]; echo(c); }
t(1);
module u(c) { c = 1 + 2; echo(c); }
u(1);
