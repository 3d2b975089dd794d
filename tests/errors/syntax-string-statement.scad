// A statement cannot be a bare string.
// expect-error: 4:1: expected a statement, found a string
// expect-exit: 65
"hello";
