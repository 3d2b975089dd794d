// A tail call keeps the call from the top level in the trace.
// expect-error: 5:17: Assertion '(k > 5)' failed: "small"
// expect-note: 7:6: called by 'f'
// expect-exit: 65
function g(k) = assert(k > 5, "small") k;
function f(k) = g(k + 1);
echo(f(2));
