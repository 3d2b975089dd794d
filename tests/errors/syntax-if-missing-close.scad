// if ( without its ')'.
// expect-error: 5:10: expected ')', found '{'
// expect-note: 5:4: to match this '('
// expect-exit: 65
if (true { cube(1); }
sphere(1);
