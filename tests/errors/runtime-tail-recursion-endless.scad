// An endless tail-recursive function (run as a loop) still stops, as in OpenSCAD.
// expect-error: 4:17: Recursion detected calling function 'f'
// expect-exit: 65
function f(n) = f(n + 1);
echo(f(0));
