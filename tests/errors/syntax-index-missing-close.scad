// An index without its ']'.
// expect-error: 5:11: expected ']', found ';'
// expect-note: 5:9: to match this '['
// expect-exit: 65
x = v[0][1;
