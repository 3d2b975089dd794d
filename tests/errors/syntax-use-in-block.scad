// use goes at the top level of a file only: OpenSCAD's syntax error elsewhere.
// expect-error: 4:14: 'use' goes at the top level of a file, not inside a block or a module
// expect-exit: 65
module m() { use <syntax-use-in-block.scad> cube(1); }
m();
