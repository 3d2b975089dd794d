// A module name without its argument list.
// expect-error: 4:5: expected '=' or '(' after 'cube', found ';'
// expect-exit: 65
cube;
