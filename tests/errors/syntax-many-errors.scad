// Five independent errors in one file: each is reported once, none cascades.
// expect-error: 9:8: expected an expression, found ';'
// expect-error: 10:10: expected ',' or ')', found ';'
// expect-note: 10:5: to match this '('
// expect-error: 11:3: expected '=' or '(' after 'c', found '=='
// expect-error: 12:10: expected ',' or ']', found ';'
// expect-error: 13:6: unexpected character '@'
// expect-exit: 65
a = 1 +;
cube(1, 2;
c == 3;
d = [1, 2;
echo(@);
ok = 1;
echo(ok);
