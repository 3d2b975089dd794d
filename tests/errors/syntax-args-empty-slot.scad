// An empty argument between two commas.
// expect-error: 4:8: expected an expression, found ','
// expect-exit: 65
echo(1,,2);
