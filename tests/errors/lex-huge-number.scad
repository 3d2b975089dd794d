// Numbers too large for a double are inf, as in OpenSCAD.
// expect-exit: 0
echo(1e999);
