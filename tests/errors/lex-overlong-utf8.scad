// An overlong encoding of '/' (0xc0 0xaf) is not valid UTF-8.
// expect-error: 4:5: invalid UTF-8: byte 0xc0
// expect-exit: 65
x = À¯;
