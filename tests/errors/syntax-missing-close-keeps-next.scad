// A call missing its ')' before ';' loses nothing after it: the error two lines down is
// found too.
// expect-error: 7:10: expected ',' or ')', found ';'
// expect-note: 7:8: to match this '('
// expect-error: 9:7: expected ',' or ']', found ';'
// expect-exit: 65
x = foo(1;
y = 2;
z = [1;
