// One ']' too many.
// expect-error: 4:11: unmatched ']' (nothing opened it)
// expect-exit: 65
a = [1, 2]];
