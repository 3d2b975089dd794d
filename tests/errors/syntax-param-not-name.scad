// A number where a parameter name belongs.
// expect-error: 5:15: expected a parameter name or ')', found '3'
// expect-note: 5:11: to match this '('
// expect-exit: 65
function f(a, 3) = a;
