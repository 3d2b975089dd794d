// sub/ow-inc.scad - included by overwrite-files.scad: its assignments replace one of the main
// script's (warned, naming it), one of its own file (warned, naming it), one of
// another included file's (silent); a module body's overwrite outside the main script is
// silent.
ow_main = 2;
ow_own = 1;
ow_own = 2;
ow_other = 2;
module ow_m() { g = 1; g = 2; echo(g = g); }
