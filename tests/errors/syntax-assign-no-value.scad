// An assignment without a value.
// expect-error: 4:5: expected an expression, found ';'
// expect-exit: 65
x = ;
