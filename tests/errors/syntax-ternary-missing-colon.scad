// a ? b without ': c'.
// expect-error: 4:10: expected ':' of the conditional 'a ? b : c', found ';'
// expect-exit: 65
x = a ? b;
