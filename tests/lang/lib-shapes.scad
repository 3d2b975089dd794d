// lib-shapes.scad - a library for use-and-include.scad: functions, modules, a variable its
// own functions read, and top-level statements that only run when included.
libvar = 10;
function lib_f(x) = x + libvar;
function lib_g() = lib_h();
function lib_h() = "private helper";
module lib_m(s = 1) { echo(lib_m = s, libvar = libvar); cube(s); }
module lib_kids() children();
echo("lib-shapes top level");
cube(libvar);
