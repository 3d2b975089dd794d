// child-block-assignments.scad - the assignments of a user module call's child block run
// once, at the call, before its arguments and in the caller's scope (OpenSCAD 2021.01); the
// block's instantiations see them, and see the module's $-variables where children() runs.
$x = 1;
module m() { $x = 2; children(); children(); }
m() { v = $x; echo(v = v, x = $x); }
module n() { echo("n body"); children(); }
n() { w = echo("assign w") 3; echo(w = w); }
module k(a) { echo(a = a); children(); }
k(echo("arg") 1) { u = echo("assign u") 5; echo(u = u); }
