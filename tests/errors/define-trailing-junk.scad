// A -D value with something after the expression.
// args: -D x=1)
// expect-stderr: <-D x>:1:2: error: unmatched ')' (nothing opened it)
// expect-exit: 65
echo(x);
