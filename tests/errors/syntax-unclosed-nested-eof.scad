// Several delimiters open at the end: the note names the innermost.
// expect-error: 5:20: expected ',' or ']', found the end of the file
// expect-note: 5:18: to match this '['
// expect-exit: 65
translate([1, 2, [3
