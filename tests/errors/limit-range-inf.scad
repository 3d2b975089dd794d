// An infinite range.
// expect-warning: 4:15: Bad range parameter in for statement: too many elements (4294967295)
// expect-exit: 0
x = [for (i = [0:1/0]) i];
