// a includes b, b includes a: the cycle is found where it closes, with the chain.
// expect-stderr: inc-cycle-b.scad:2:1: error: 'inc-cycle-a.scad' is already being included (an include cycle)
// expect-stderr: inc-cycle-a.scad:2:1: note: included from here
// expect-note: 6:1: included from here
// expect-exit: 65
include <inc-cycle-a.scad>
