// A missing include only warns, as in OpenSCAD; the rest runs.
// expect-warning: 4:1: Can't open include file 'no-such-file.scad'.
// expect-exit: 0
include <no-such-file.scad>
echo("after");
