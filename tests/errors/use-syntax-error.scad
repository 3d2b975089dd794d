// A library with a syntax error stops the run; its error names the library.
// expect-stderr: lib-syntax.scad:2:25: error: expected an expression, found '}'
// expect-exit: 65
use <lib-syntax.scad>
libmod();
