// recursion.scad - recursion within OpenSCAD's limits: self tail calls in any tail
// position (?: branches, let, assert and echo bodies, a bare call) loop up to 1,000,000
// times, for named functions and for function literals; ordinary and mutual recursion a
// few thousand deep; recursive modules.
function cnt(n, acc = 0) = n == 0 ? acc : cnt(n - 1, acc + 1);
echo(cnt(1000000));
function viaLet(n) = n <= 0 ? "let" : let (m = n - 1) viaLet(m);
function viaAssert(n) = assert(n >= 0) n == 0 ? "assert" : viaAssert(n - 1);
echo(viaLet(500000), viaAssert(500000));
lit = function(n, acc = []) n == 0 ? len(acc) : lit(n - 1, n % 1000 == 0 ? concat(acc, [n]) : acc);
echo(lit(300000));
function sum(v, i = 0) = i >= len(v) ? 0 : v[i] + sum(v, i + 1);
echo(sum([for (i = [1:3000]) i]));
function isEven(n) = n == 0 ? true : isOdd(n - 1);
function isOdd(n) = n == 0 ? false : isEven(n - 1);
echo(isEven(3000), isOdd(2999), isEven(7));
function ack(m, n) = m == 0 ? n + 1 : n == 0 ? ack(m - 1, 1) : ack(m - 1, ack(m, n - 1));
echo(ack(2, 3));
function tailEcho(n) = n == 0 ? "done" : echo(n = n) tailEcho(n - 1);
echo(tailEcho(3));
function dollar(n) = n == 0 ? $d : let ($d = n) dollar(n - 1);
echo(dollar(5));
module tower(n) if (n > 0) { cube(n); translate([0, 0, n]) tower(n - 1); }
tower(3);
function flatten(v) = [for (e = v) each is_list(e) ? flatten(e) : [e]];
echo(flatten([1, [2, [3, [4, [5]]]], [[6]]]));
