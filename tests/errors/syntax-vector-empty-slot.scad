// Empty slots between and after elements are accepted, as in OpenSCAD ([1,,2] is [1, 2]),
// but not before the first element.
// expect-error: 5:6: expected an expression, found ','
// expect-exit: 65
x = [,1];
