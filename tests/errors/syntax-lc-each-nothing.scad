// each needs something to expand.
// expect-error: 4:10: expected an expression, found ']'
// expect-exit: 65
x = [each];
