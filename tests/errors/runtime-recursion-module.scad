// A module that instantiates itself without end (depth bounded for speed).
// args: --max-depth 1000
// expect-error: 5:15: Recursion detected calling module 'm'
// expect-exit: 65
module m(n) { m(n + 1); }
m(0);
