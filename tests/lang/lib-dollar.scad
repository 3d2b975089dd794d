// lib-dollar.scad - a used library whose top level is impure (it echoes), so each call
// evaluates it again under the caller: its $-lookups go through the relinked scope.
$q = 100;
w = echo("lib top") 3;
function lf() = [$q, $fn];
function lrec(n, acc = []) = n == 0 ? acc : let($q = n) lrec(n - 1, concat(acc, [lf()]));
module lm() { echo("lm", $q, lf()); children(); }
