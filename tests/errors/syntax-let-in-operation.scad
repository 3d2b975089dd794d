// let, assert, echo and function literals bind weaker than every operator.
// expect-error: 4:9: expected an expression (put 'let' (...) ... in parentheses to use it inside an operation), found 'let'
// expect-exit: 65
x = 1 + let(a = 2) a;
