// '@' is no operator.
// expect-error: 4:6: unexpected character '@'
// expect-exit: 65
echo(@);
