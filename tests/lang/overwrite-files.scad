// overwrite-files.scad - "was assigned on line N but was overwritten" across included files,
// as OpenSCAD words it (and when it says nothing).
ow_main = 1;
include <sub/ow-first.scad>
include <sub/ow-inc.scad>
ow_lib = 2;  // the main script overriding a library: silent
x = 1;
x = 2;
echo(ow_main, ow_own, ow_other, ow_lib, x);
ow_m();
module mm() { h = 1; h = 2; echo(h = h); }
mm();
