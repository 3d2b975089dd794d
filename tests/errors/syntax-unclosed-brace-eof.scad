// A block still open at the end of the file: the note points at its '{'.
// expect-error: 6:13: expected '}', found the end of the file
// expect-note: 5:9: to match this '{'
// expect-exit: 65
union() {
    cube(1);
