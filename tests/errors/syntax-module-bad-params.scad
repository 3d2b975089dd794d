// A parameter list that runs into the body.
// expect-error: 5:11: expected a parameter name or ')', found '{'
// expect-note: 5:9: to match this '('
// expect-exit: 65
module m( { cube(1); }
m();
