// ((1 + 2); lacks a ')'.
// expect-error: 5:13: expected ')', found ';'
// expect-note: 5:5: to match this '('
// expect-exit: 65
a = ((1 + 2);
b = 3;
