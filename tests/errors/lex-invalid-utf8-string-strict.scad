// The same under --strict is an error.
// args: --strict
// expect-error: 5:9: invalid UTF-8 in a string: byte 0xff is kept as it is
// expect-exit: 65
x = "abcÿ";
