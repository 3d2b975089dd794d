// A failed assert two calls deep: the trace names each call, innermost first.
// expect-error: 6:17: Assertion '(k > 5)' failed: "small"
// expect-note: 7:17: called by 'g'
// expect-note: 8:6: called by 'f'
// expect-exit: 65
function g(k) = assert(k > 5, "small") k;
function f(k) = g(k + 1) + 0;
echo(f(2));
