// A right-to-left override (U+202E) cannot reorder what the terminal shows: the source
// line prints it as U+FFFD.
// expect-error: 5:5: unexpected character '�' (U+202E); names are ASCII letters, digits and '_'
// expect-exit: 65
x = ‮1;
