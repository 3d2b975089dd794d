// Too many positional arguments are dropped.
// expect-warning: 5:6: Too many unnamed arguments supplied
// expect-exit: 0
function f(a) = a;
echo(f(1, 2, 3));
