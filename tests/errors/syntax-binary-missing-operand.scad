// An operator without its right operand; the next lines still parse.
// expect-error: 4:8: expected an expression, found ';'
// expect-exit: 65
x = 1 +;
y = 2;
echo(y);
