// A module call inside a block without its ';'.
// expect-error: 4:30: expected ';' after 'cube(...)', found '}'
// expect-exit: 65
union() { sphere(1); cube(1) }
