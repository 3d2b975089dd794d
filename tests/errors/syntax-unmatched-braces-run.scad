// Several stray '}' in a row are one error, not three.
// expect-error: 4:1: unmatched '}' (nothing opened it)
// expect-exit: 65
}}}
cube(1);
