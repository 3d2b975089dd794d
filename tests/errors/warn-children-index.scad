// children(5) with one child (OpenSCAD gives this warning no place, and qcsg follows).
// expect-stderr: qcsg: warning: Children index (5) out of bounds (1 children)
// expect-exit: 0
module m() { children(5); }
m() cube(1);
