// [1,,2] has an empty element.
// expect-error: 4:8: expected an expression, found ','
// expect-exit: 65
x = [1,,2];
