// translate( without its ')': the child call is found instead.
// expect-error: 5:19: expected ',' or ')', found 'cube'
// expect-note: 5:10: to match this '('
// expect-exit: 65
translate([1,2,3] cube(1);
sphere(2);
