// A -D value that does not parse names its pseudo-file.
// args: -D x=(
// expect-stderr: <-D x>:1:2: error: expected an expression, found the end of the file
// expect-exit: 65
echo(x);
