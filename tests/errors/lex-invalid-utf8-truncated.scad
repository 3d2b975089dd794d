// A UTF-8 sequence cut short (0xc3 needs a continuation byte).
// expect-error: 4:1: invalid UTF-8: byte 0xc3
// expect-exit: 65
Ã(1);
