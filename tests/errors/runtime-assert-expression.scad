// assert() as an expression.
// expect-error: 5:5: Assertion '(len(v) == 3)' failed: "need a 3-vector"
// expect-exit: 65
v = [1, 2];
x = assert(len(v) == 3, "need a 3-vector") v;
