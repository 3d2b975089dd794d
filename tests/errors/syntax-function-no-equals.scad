// function f(x) x + 1 lacks '='.
// expect-error: 4:15: expected '=' after the parameters of a function, found 'x'
// expect-exit: 65
function f(x) x + 1;
echo(1);
