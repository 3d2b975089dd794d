// A list comprehension for without '('.
// expect-error: 4:10: expected '(' after 'for', found 'i'
// expect-exit: 65
x = [for i = [0:3] i];
