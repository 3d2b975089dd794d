// assert() inside an operation needs parentheses, as in OpenSCAD.
// expect-error: 4:24: expected an expression (put 'assert' (...) ... in parentheses to use it inside an operation), found 'assert'
// expect-exit: 65
function g(n) = f(n) * assert(n > 0) n;
