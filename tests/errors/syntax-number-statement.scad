// A statement cannot start with a number.
// expect-error: 4:1: expected a statement, found '3'
// expect-exit: 65
3 = x;
