// true is not a name.
// expect-error: 4:1: expected a statement, found 'true'
// expect-exit: 65
true = 1;
