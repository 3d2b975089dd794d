// No coercion between types.
// expect-warning: 4:5: undefined operation (string + number)
// expect-exit: 0
x = "a" + 1;
