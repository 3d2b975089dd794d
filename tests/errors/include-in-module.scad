// An include inside a module body: its error still names its place and chain.
// expect-stderr: inc-chain-2.scad:2:9: error: expected an expression, found ';'
// expect-note: 6:5: included from here
// expect-exit: 65
module m() {
    include <inc-chain-2.scad>
}
