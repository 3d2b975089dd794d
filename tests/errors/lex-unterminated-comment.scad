// A block comment without '*/'.
// expect-error: 5:1: unterminated comment: '/*' has no closing '*/'
// expect-exit: 65
x = 1;
/* the comment
cube(1);
