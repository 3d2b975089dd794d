// tail-recursion.scad - a tail call in a ?: branch (or a let/assert/echo body) runs in a loop:
// a million steps neither grow the C stack nor hit the recursion limit.  Non-tail recursion
// 50,000 deep also works (OpenSCAD 2021.01 stops near 10,000).
// expect-echo: 1e+6
// expect-echo: 1e+6
// expect-echo: 50000
function count(n, acc = 0) = n == 0 ? acc : count(n - 1, acc + 1);
echo(count(1000000));
function viaLet(n, acc = 0) = let (m = n - 1) n == 0 ? acc : viaLet(m, acc + 1);
echo(viaLet(1000000));
function depth(n) = n == 0 ? 0 : 1 + depth(n - 1);
echo(depth(50000));
