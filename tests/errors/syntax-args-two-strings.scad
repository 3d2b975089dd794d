// Adjacent strings do not concatenate.
// expect-error: 5:10: expected ',' or ')', found a string
// expect-note: 5:5: to match this '('
// expect-exit: 65
echo("a" "b");
