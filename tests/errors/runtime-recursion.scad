// Deep non-tail recursion stops with an error, not a crash.
// expect-error: 4:34: Recursion detected calling function 'f'
// expect-exit: 65
function f(n) = n <= 0 ? 0 : 1 + f(n - 1);
echo(f(1e7));
