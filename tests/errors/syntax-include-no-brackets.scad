// include needs <file>; the next statement still parses.
// expect-error: 4:9: expected '<file>' after 'include', found 'x'
// expect-exit: 65
include x.scad;
cube(1);
