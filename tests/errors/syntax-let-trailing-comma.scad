// let() takes no trailing ',' either.
// expect-error: 4:15: expected an argument after ',', found ')'
// expect-exit: 65
x = let(a = 1,) a;
