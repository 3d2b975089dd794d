// A string without its closing quote: one error at the opening quote, and the rest of
// the file is inside the string, so nothing cascades.
// expect-error: 6:5: unterminated string: '"' has no closing '"'
// expect-exit: 65
cube(1);
x = "abc;
cube(2);
