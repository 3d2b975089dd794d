// Empty argument slots are accepted before and between arguments, as in OpenSCAD
// (echo(,1,,2)), but a list of nothing but commas is not.
// expect-error: 5:7: expected an expression, found ')'
// expect-exit: 65
echo(,);
