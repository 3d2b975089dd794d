// An unknown module under --strict.
// args: --strict
// expect-error: 5:1: Ignoring unknown module 'nosuch'
// expect-exit: 65
nosuch();
