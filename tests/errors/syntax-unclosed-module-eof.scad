// A module body still open at the end: the inner statements parsed fine.
// expect-error: 8:9: expected '}', found the end of the file
// expect-note: 5:12: to match this '{'
// expect-exit: 65
module m() {
    cube(1);

echo(1);
