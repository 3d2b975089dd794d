// Recursion through children() of a wrapper module.
// args: --max-depth 1000
// expect-error: 6:30: Recursion detected calling module 'r'
// expect-exit: 65
module m() { children(); }
module r(n) { if (n > 0) m() r(n - 1); }
r(1e6);
