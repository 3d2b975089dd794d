// len() of a number.
// expect-warning: 4:6: len() parameter could not be converted
// expect-exit: 0
echo(len(5));
