// lib-scopes.scad - a library for use-scopes.scad whose top level is not pure: it echoes
// and reads a $-variable of its caller, so it runs again on every call from outside.
$lib = "L";
lv = echo("lib-scopes top level") 1;
lt = $myv;
function f() = [lv, $fn, $lib, lt];
function rec(n) = n == 0 ? f() : rec(n - 1);
module m() { echo(m = [$fn, $lib, lt]); inner(); }
module inner() { echo(inner = [$fn, $lib]); children(); }
