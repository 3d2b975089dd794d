// A range has at most three parts.
// expect-error: 5:11: expected ']' after the range, found ':'
// expect-note: 5:5: to match this '['
// expect-exit: 65
x = [0:1:5:6];
