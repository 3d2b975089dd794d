// A failed assert at the bottom of a recursive module.
// expect-error: 8:10: Assertion 'false' failed: "bottom"
// expect-note: 7:16: called by 'm'
// expect-note: 10:1: called by 'm'
// expect-exit: 65
module m(n) {
    if (n > 0) m(n - 1);
    else assert(false, "bottom");
}
m(3);
