// A for() over a range of 10^12 elements warns as OpenSCAD does (with its 32-bit count) and does nothing.
// expect-warning: 4:10: Bad range parameter in for statement: too many elements (3567587328)
// expect-exit: 0
for (i = [0:1e12]) cube(i);
