// A missing ';' at the end of a line is reported after the last token, and the next
// line still parses: y's echo runs into no second error.
// expect-error: 5:6: expected ';' after the assignment, found 'y'
// expect-exit: 65
x = 1
y = 2;
echo(y);
