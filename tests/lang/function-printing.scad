// function-printing.scad - how echo and str print function literals: fully parenthesised
// operators, unary plus dropped, calls of a non-name callee parenthesised, comprehensions
// (one binding per for, bodies in parentheses), let/assert/echo prefixes, defaults, nested
// literals and every literal kind.
echo(str(function(x) x), str(function(x, y = 2) x + y * 3), str([1:2]), str([1:0.5:2]));
f = function(a, b) a ? b : [a, -b, !a, a.x, a[0], f(a), a(1)(2)];
echo(f);
g = function() let(x = 1, y = x) [for (i = [0:2]) if (i > 0) i else 2, each [1], for (i = 0; i < 2; i = i + 1) i];
echo(g);
h = function(x) assert(x > 0, "pos") echo("hi", x) x % 2 == 0 && x != 4 || x >= 3 ? "a\"b\\c\n" : undef;
echo(h);
k = function(x) -x + +x - (x - 1) * (x / 2) ^ 2 ^ 3 - -2;
echo(k);
m = function(v = [1, 2, [3]], r = [0:2:10], s = "q") [v, r, s, true, false, 1e-7, 1e20, 0.1];
echo(m);
n = function(x) function(y) x + y;
echo(n, n(1));
f1 = function(a) [f1(a)[0], (a)[0], [1,2][a], a.x.y, (a+1).x, -(a+1), !(a && a), a(1)[2](3), (function(y) y)(2), [a:a], [a:1:a], (a ? 1 : 2) ? 3 : 4, a ? 1 : a ? 2 : 3];
echo(f1);
f2 = function(a) let(b = a) b;
echo(f2);
f3 = function(a) [for (x = a, y = a) x, for (x = a) let(y = x) y, if (a) 1, if (a) each a else 2, [for (z=a) z][0], (a), -a[0], - -a, !!a];
echo(f3);
f4 = function(x) echo(x) assert(x) x;
echo(f4, function() undef, function(x) echo(x), function(x) assert(x));
f5 = function(a) let(b = a) [for (x = a) if (x) for (y = x) y];
echo(f5);
