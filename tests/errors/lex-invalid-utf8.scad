// A byte that is not UTF-8 outside a string.
// expect-error: 4:5: invalid UTF-8: byte 0xff
// expect-exit: 65
x = ÿ;
