// A C-style for that never ends and keeps nothing stops at its iteration limit
// (10,000,000 iterations, about two seconds) with a located error, not a hang;
// the memory limit cannot catch it since nothing is kept.
// expect-error: 6:6: for loop ran more than
// expect-exit: 65
x = [for (i = 0; true; i = i + 1) 0][0];
