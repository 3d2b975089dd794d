// An OFF face with a point index past the points: the error names the line and the face.
// expect-error: 4:22: import("mesh/bad-index.off"): line 6: face 0: expected a point index from 0 to 2
// expect-exit: 65
translate([1, 0, 0]) import(file = "mesh/bad-index.off");
