// A named argument without its value.
// expect-error: 4:11: expected an expression, found ')'
// expect-exit: 65
x = f(a = );
