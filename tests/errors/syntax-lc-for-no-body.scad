// A list comprehension for without its body.
// expect-error: 4:22: expected an expression, found ']'
// expect-exit: 65
x = [for (i = [0:3]) ];
