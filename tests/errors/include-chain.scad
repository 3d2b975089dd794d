// An error two includes deep shows both links of the chain, innermost first.
// expect-stderr: inc-chain-2.scad:2:9: error: expected an expression, found ';'
// expect-stderr: inc-chain-1.scad:2:1: note: included from here
// expect-note: 6:1: included from here
// expect-exit: 65
include <inc-chain-1.scad>
