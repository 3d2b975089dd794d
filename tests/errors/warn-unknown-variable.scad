// An unknown variable is undef, with OpenSCAD's warning.
// expect-warning: 4:6: Ignoring unknown variable 'nosuch'
// expect-exit: 0
echo(nosuch);
