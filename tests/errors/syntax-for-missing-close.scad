// for ( without its ')'.
// expect-error: 5:16: expected ',' or ')', found 'cube'
// expect-note: 5:5: to match this '('
// expect-exit: 65
for (i = [0:3] cube(i);
