// functions.scad - function definitions and calls: defaults, named and positional
// arguments, too many or unknown arguments, recursion (tail calls through ?: and let run
// in constant stack: cnt(100000)), function literals, closures, currying, composition,
// calling what is not a function, namespaces (a variable holding a literal wins over a
// function of the same name), and how literals print.
function add(a, b = 2) = a + b;
echo(add(1), add(1, 3), add(b = 5, a = 1), add(b = 5, 1), add(), add(1, 2, 3));
function cnt(n, acc = 0) = n == 0 ? acc : cnt(n - 1, acc + 1);
echo(cnt(100000));
function fact(n) = n <= 1 ? 1 : n * fact(n - 1);
echo(fact(10), fact(20), fact(170), fact(171));
function fib(n) = n < 2 ? n : fib(n - 1) + fib(n - 2);
echo([for (i = [0:15]) fib(i)]);
x = 3;
sq = function(v) v * v;
echo(sq(4), sq, is_function(sq), sq(x));
mk = function(n) function(v) v * n;
echo(mk(2)(5), mk(3), [for (k = [1:3]) mk(k)(10)]);
function mk2(n) = function(x) x * n;
echo(mk2(2)(5));
echo((function(a, b = 10) a + b)(1), (function() 42)(), (function(f) f(2))(sq));
compose = function(f, g) function(x) f(g(x));
echo(compose(sq, function(x) x + 1)(3));
echo(undef(1), 5(1), "f"(1), sq(1)(2), [sq][0](3), nosuch(1));
y = 1;
cl = function() y;
y2 = cl();
echo(y2);
echo(let (f = function(n) n <= 0 ? 0 : n + f(n - 1)) f(3));
rec = function(n) n <= 0 ? "done" : rec(n - 1);
echo(rec(5), rec(10000));
function tail(n) = n <= 0 ? "tail" : let (m = n - 1) tail(m);
echo(tail(50000));
function tail2(n) = assert(n >= 0) n == 0 ? "t2" : tail2(n - 1);
echo(tail2(20000));
function vf() = [1, 2, 3];
echo(vf()[1], vf().z, len(vf()));
function noargs() = "none";
echo(noargs(), noargs(1), noargs(a = 1));
echo(sq(v = 3), sq(w = 3), sq($fn = 3), sq(3, $fn = 4));
function dol(x) = [x, $fn];
echo(dol(1, $fn = 7), dol(1), dol($fn = 9, x = 2));
function df(a = [1, 2], b = "s", c = undef, d = function() 1) = [a, b, c, d];
echo(df());
f = function(x) x * 100;
function f(x) = x;
echo(f(2));
echo(str(sq), str([sq]), [sq, mk]);
