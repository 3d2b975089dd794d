// if without '(' around the condition.
// expect-error: 4:4: expected '(' after 'if', found 'true'
// expect-exit: 65
if true cube(1);
