// Two arguments without a ',' between them.
// expect-error: 5:15: expected ',' or ')', found '3'
// expect-note: 5:5: to match this '('
// expect-exit: 65
echo(x = 1, 2 3);
