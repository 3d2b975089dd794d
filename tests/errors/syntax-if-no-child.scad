// if (...) directly followed by the end of a block.
// expect-error: 4:21: expected a statement after 'if (...)', found '}'
// expect-exit: 65
union() { if (true) }
