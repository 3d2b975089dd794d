// A C-style for with its condition not followed by ';'.
// expect-error: 4:24: expected ';' after the condition of a C-style for, found 'i'
// expect-exit: 65
x = [for (i = 0; i < 3 i = i + 1) i];
