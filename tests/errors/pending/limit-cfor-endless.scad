// PENDING (lang/eval.c): a C-style for that never ends and keeps nothing runs 10^8
// iterations (about 20 s, a minute under ASan) before its limit; it should stop within
// a second or two.
// expect-error: 6:6: for loop ran more than
// expect-exit: 65
x = [for (i = 0; true; i = i + 1) 0][0];
