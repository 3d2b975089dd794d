// An empty index.
// expect-error: 4:7: expected an expression, found ']'
// expect-exit: 65
x = v[];
