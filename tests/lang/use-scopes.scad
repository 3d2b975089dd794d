// use-scopes.scad - a call into a used file evaluates that file's top-level assignments
// for the call, as OpenSCAD 2021.01 does: their echoes and warnings repeat per call, they
// see the caller's $-variables, and the file's own $-variables ($fn at its top) hold in
// its modules and functions and in the children passed to them.  Calls inside the file
// do not evaluate it again.
use <lib-scopes.scad>
use <lib-scopes-pure.scad>
use <lib-scopes-warn.scad>
echo(f = f());
echo(rec = rec(3));
m();
m($fn = 7);
echo(let($myv = "x") f());
$lib = "main";
module mm() { $fn = 9; m(); }
mm();
ball();
ball($fn = 6);
holder() echo(child = $fn);
holder() sphere(1);
module caller() { $caller = "c"; warned(); warned(); }
caller();
