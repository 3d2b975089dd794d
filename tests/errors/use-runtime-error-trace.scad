// A failed assert inside a library function shows the call from the main file.
// expect-stderr: lib-assert.scad:2:24: error: Assertion '(x > 0)' failed: "x must be positive"
// expect-note: 6:6: called by 'positive'
// expect-exit: 65
use <lib-assert.scad>
echo(positive(-1));
