// vector * vector of different lengths.
// expect-warning: 4:5: vector*vector requires matching lengths (2 != 3)
// expect-exit: 0
x = [1, 2] * [1, 2, 3];
