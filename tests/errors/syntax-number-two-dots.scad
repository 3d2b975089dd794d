// 1.2.3 is the number 1.2 followed by .3.
// expect-error: 4:8: expected ';' after the assignment, found '.3'
// expect-exit: 65
x = 1.2.3;
