// Names are ASCII.
// expect-error: 4:2: unexpected character 'é' (U+00E9); names are ASCII letters, digits and '_'
// expect-exit: 65
ré = 1;
