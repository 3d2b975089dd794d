// An unknown module gives no geometry.
// expect-warning: 4:1: Ignoring unknown module 'nosuch'
// expect-exit: 0
nosuch(1);
cube(1);
