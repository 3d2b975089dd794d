// --strict on a clean script changes nothing.
// args: --strict
// expect-exit: 0
cube(1);
