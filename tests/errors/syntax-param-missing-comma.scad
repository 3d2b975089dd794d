// Two parameters without a ',' between them.
// expect-error: 5:12: expected ',' or ')', found 'b'
// expect-note: 5:9: to match this '('
// expect-exit: 65
module m(a b) cube(a);
