// A vector that runs into ';'.
// expect-error: 5:13: expected ',' or ']', found ';'
// expect-note: 5:5: to match this '['
// expect-exit: 65
x = [1, 2, 3;
y = 4;
