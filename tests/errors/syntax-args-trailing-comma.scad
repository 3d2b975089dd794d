// OpenSCAD takes a trailing ',' in a vector but not in an argument list.
// expect-error: 4:11: expected an argument after ',', found ')'
// expect-exit: 65
echo(1, 2,);
