// A call in tail position (a branch of ?:, the body of let/assert/echo) runs in a loop,
// so this needs no stack however large n is.
function count(n, acc = 0) = n == 0 ? acc : count(n - 1, acc + 1);
echo(count(1000000));
// Other recursion nests; qcsg allows 100000 levels (--max-depth); OpenSCAD stops near 8000.
function depth(n) = n == 0 ? 0 : 1 + depth(n - 1);
echo(depth(50000));
