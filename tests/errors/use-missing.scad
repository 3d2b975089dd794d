// A missing library only warns; its modules are then unknown (another warning).
// expect-warning: 5:1: Can't open library 'no-such-lib.scad'.
// expect-warning: 6:1: Ignoring unknown module 'libmod'
// expect-exit: 0
use <no-such-lib.scad>
libmod();
