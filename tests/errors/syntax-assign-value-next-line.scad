// The value is missing and the ';' is on the next line: the caret is after the '='.
// expect-error: 4:4: expected an expression, found ';'
// expect-exit: 65
x =
;
