// A function literal needs its parameter list.
// expect-error: 4:14: expected '(' after 'function', found 'x'
// expect-exit: 65
f = function x x + 1;
