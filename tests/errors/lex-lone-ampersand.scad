// & alone is no operator.
// expect-error: 4:7: unexpected character '&' (did you mean '&&'?)
// expect-exit: 65
x = a & b;
