// Recursion through a function literal.
// expect-error: 4:34: Recursion detected calling function 'f'
// expect-exit: 65
f = function(n) n == 0 ? 0 : 1 + f(n - 1);
echo(f(1e6));
