// A NUL byte in an included script is named where it is.
// expect-stderr: inc-nul.scad:2:7: error: unexpected NUL byte (a script is text)
// expect-note: 5:1: included from here
// expect-exit: 65
include <inc-nul.scad>
