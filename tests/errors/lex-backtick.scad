// A backtick.
// expect-error: 4:5: unexpected character '`'
// expect-exit: 65
x = `1`;
