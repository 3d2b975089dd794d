// else with no if before it.
// expect-error: 4:1: 'else' without an 'if' before it
// expect-exit: 65
else cube(1);
