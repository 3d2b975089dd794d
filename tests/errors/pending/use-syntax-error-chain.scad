// PENDING (lang/env.c): a syntax error in a used library should show "used from here" and
// be the only error (today a second error, "cannot use ...: it has syntax errors", follows).
// expect-stderr: lib-syntax.scad:2:25: error: expected an expression, found '}'
// expect-note: 6:1: used from here
// expect-exit: 65
use <../lib-syntax.scad>
libmod();
