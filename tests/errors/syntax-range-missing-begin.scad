// A range without its beginning.
// expect-error: 4:6: expected an expression, found ':'
// expect-exit: 65
x = [:2];
