// Including a binary file (here, random bytes) gives one error, not twenty.
// expect-stderr: inc-binary.scad:1:1: error: this is not a script: it holds binary data
// expect-note: 5:1: included from here
// expect-exit: 65
include <inc-binary.scad>
