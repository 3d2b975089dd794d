// Thirty errors: twenty are reported, then the parser stops with a note.
// expect-error: 25:5: expected an expression, found ';'
// expect-error: 26:5: expected an expression, found ';'
// expect-error: 27:5: expected an expression, found ';'
// expect-error: 28:5: expected an expression, found ';'
// expect-error: 29:5: expected an expression, found ';'
// expect-error: 30:5: expected an expression, found ';'
// expect-error: 31:5: expected an expression, found ';'
// expect-error: 32:5: expected an expression, found ';'
// expect-error: 33:5: expected an expression, found ';'
// expect-error: 34:5: expected an expression, found ';'
// expect-error: 35:5: expected an expression, found ';'
// expect-error: 36:5: expected an expression, found ';'
// expect-error: 37:5: expected an expression, found ';'
// expect-error: 38:5: expected an expression, found ';'
// expect-error: 39:5: expected an expression, found ';'
// expect-error: 40:5: expected an expression, found ';'
// expect-error: 41:5: expected an expression, found ';'
// expect-error: 42:5: expected an expression, found ';'
// expect-error: 43:5: expected an expression, found ';'
// expect-error: 44:5: expected an expression, found ';'
// expect-stderr: qcsg: note: stopping after 20 errors
// expect-exit: 65
//
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
x = ;
