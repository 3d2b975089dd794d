// PENDING (lang/exec.c): a module recursing to the default depth takes minutes, because
// $parent_modules is counted along the whole call chain at every call (quadratic).
// expect-error: 5:15: Recursion detected calling module 'm'
// expect-exit: 65
module m(n) { m(n + 1); }
m(0);
