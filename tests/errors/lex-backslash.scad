// A backslash outside a string.
// expect-error: 4:7: unexpected character '\'
// expect-exit: 65
x = 1 \ 2;
