// A modifier needs a module call after it.
// expect-error: 4:2: expected a module call after the modifier, found ';'
// expect-exit: 65
!;
