// A C-style for that never ends and keeps nothing stops at its iteration limit
// (1,000,000 iterations, as in OpenSCAD, with its message) with a located error, not a
// hang; the memory limit cannot catch it since nothing is kept.
// expect-error: 6:6: For loop counter exceeded limit
// expect-exit: 65
x = [for (i = 0; true; i = i + 1) 0][0];
