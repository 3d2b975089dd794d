// A runtime error in an included file: the error names that file, the include is a note.
// expect-stderr: inc-assert.scad:2:1: error: Assertion 'false' failed: "from the include"
// expect-note: 5:1: included from here
// expect-exit: 65
include <inc-assert.scad>
