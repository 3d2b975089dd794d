// A trace of 100 calls shows the innermost and outermost ones around a count.
// args: --max-depth 100
// expect-error: 7:34: Recursion detected calling function 'f'
// expect-stderr: more calls of 'f' ...
// expect-note: 8:6: called by 'f'
// expect-exit: 65
function f(n) = n <= 0 ? 0 : 1 + f(n - 1);
echo(f(1e7));
