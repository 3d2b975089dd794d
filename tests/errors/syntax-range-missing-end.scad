// A range without its end.
// expect-error: 4:8: expected an expression, found ']'
// expect-exit: 65
x = [1:];
