// function f(x) = ; has no body.
// expect-error: 4:17: expected an expression, found ';'
// expect-exit: 65
function f(x) = ;
echo(f(1));
