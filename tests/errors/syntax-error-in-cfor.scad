// An error inside a C-style for of a list comprehension: the ';' inside its '(' are no
// statement ends, so the rest of the for is skipped quietly.
// expect-error: 5:13: expected ',', ';' or ')', found '0'
// expect-exit: 65
x = [for (i 0; i < 3; i = i + 1) each [i, i]];
y = 2;
