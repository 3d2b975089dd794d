// A run of stray closers after a statement is one error.
// expect-error: 4:7: unmatched ']' (nothing opened it)
// expect-exit: 65
x = 1 ]]];
y = 2;
