// a module may be called echo() (the builtin) but not defined so: OpenSCAD's syntax error.
// expect-error: 4:8: expected a module name after 'module', found 'echo'
// expect-exit: 65
module echo() cube(1);
