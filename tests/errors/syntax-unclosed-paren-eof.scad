// A call still open at the end of the file.
// expect-error: 5:6: expected an expression, found the end of the file
// expect-note: 5:5: this '(' is never closed
// expect-exit: 65
cube(
