// A syntax error in an included file names that file, with the include as a note; the
// statements after the include still parse.
// expect-stderr: inc-syntax.scad:3:6: error: expected an expression, found the end of the file
// expect-stderr: inc-syntax.scad:3:5: note: this '(' is never closed
// expect-note: 8:1: included from here
// expect-exit: 65
echo("before");
include <inc-syntax.scad>
echo("after");
