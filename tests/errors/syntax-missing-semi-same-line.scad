// Two statements on a line without ';' between them.
// expect-error: 4:7: expected ';' after the assignment, found 'b'
// expect-exit: 65
a = 1 b = 2;
