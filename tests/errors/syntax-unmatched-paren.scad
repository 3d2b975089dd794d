// One ')' too many.
// expect-error: 4:12: unmatched ')' (nothing opened it)
// expect-exit: 65
a = (1 + 2));
b = 3;
