// use imports modules and functions only: the library's variable stays unknown.
// expect-warning: 6:6: Ignoring unknown variable 'libvar'
// expect-exit: 0
use <lib-ok.scad>
echo(libfn(2));
echo(libvar);
