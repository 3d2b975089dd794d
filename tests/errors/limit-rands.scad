// rands() asked for 10^9 numbers.
// expect-warning: 4:5: rands() count 1000000000 is too large
// expect-exit: 0
x = rands(0, 1, 1e9);
