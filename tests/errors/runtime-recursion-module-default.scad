// A module recursing without end stops at the default depth limit in seconds:
// $parent_modules is counted from the caller's scope, not along the chain.
// expect-error: 5:15: Recursion detected calling module 'm'
// expect-exit: 65
module m(n) { m(n + 1); }
m(0);
