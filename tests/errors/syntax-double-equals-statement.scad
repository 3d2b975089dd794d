// == where = was meant.
// expect-error: 4:3: expected '=' or '(' after 'x', found '=='
// expect-exit: 65
x == 3;
