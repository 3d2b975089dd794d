// A statement that starts with ',' after a complete one: one error, and the parser moves
// on (it once reported the same place twenty times).
// expect-error: 6:1: expected a statement, found ','
// expect-exit: 65
x = 1;
, cube(1);
echo(2);
