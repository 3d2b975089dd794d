// Bytes that are not UTF-8 inside a string are kept, with a warning.
// expect-warning: 4:9: invalid UTF-8 in a string: byte 0xff is kept as it is
// expect-exit: 0
x = "abcÿþ";
echo(len(x) > 0);
