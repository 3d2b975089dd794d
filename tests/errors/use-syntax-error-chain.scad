// A syntax error in a used library is reported once, at its place, with a note at the
// use that brought the library in.
// expect-stderr: lib-syntax.scad:2:25: error: expected an expression, found '}'
// expect-note: 6:1: used from here
// expect-exit: 65
use <lib-syntax.scad>
libmod();
