// Two libraries that use each other do not loop.
// expect-exit: 0
use <lib-cycle-a.scad>
echo(fa(1));
