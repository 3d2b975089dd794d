// A binary STL shorter than its triangle count says.
// expect-error: 4:1: import("mesh/short.stl"): a binary STL of 2 triangles has 184 bytes, this file 144
// expect-exit: 65
import("mesh/short.stl");
