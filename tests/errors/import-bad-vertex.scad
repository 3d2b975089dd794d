// A malformed ASCII STL: the error names the file's line.
// expect-error: 4:1: import("mesh/bad-vertex.stl"): line 5: expected three numbers after 'vertex'
// expect-exit: 65
import("mesh/bad-vertex.stl");
