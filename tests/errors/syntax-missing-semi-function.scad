// A function definition without ';', then another definition on the next line.
// expect-error: 4:22: expected ';' after the function definition, found 'function'
// expect-exit: 65
function f(x) = x + 1
function g(x) = f(x) * 2;
echo(g(1));
