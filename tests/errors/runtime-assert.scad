// A failed assert at the top level.
// expect-error: 4:1: Assertion '(1 > 2)' failed: "one is not more than two"
// expect-exit: 65
assert(1 > 2, "one is not more than two");
echo("not reached");
