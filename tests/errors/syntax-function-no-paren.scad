// function f = 1; lacks its parameter list.
// expect-error: 4:12: expected '(' after the function name, found '='
// expect-exit: 65
function f = 1;
