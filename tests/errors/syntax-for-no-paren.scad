// for without '('.
// expect-error: 4:5: expected '(' after 'for', found 'i'
// expect-exit: 65
for i = [0:3] cube(i);
