// A '}' that closes nothing, then the file goes on.
// expect-error: 4:9: unmatched '}' (nothing opened it)
// expect-exit: 65
cube(1);}
sphere(1);
