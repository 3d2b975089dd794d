// An escape character (0x1b) in the source: named, and not sent raw to the terminal.
// expect-error: 4:5: unexpected control character 0x1b
// expect-exit: 65
x = [31m;
