// Windows line ends: the columns are right and the caret is on the right line.
// expect-error: 4:8: expected an expression, found ';'
// expect-exit: 65
x = 1 +;
y = 2;
