// dollar-use.scad - $-variables read by the functions and modules of a used library,
// through its re-evaluated top level and a tail-recursive $-parameter.
use <lib-dollar.scad>
$fn = 7;
echo(lf());
echo(lrec(3));
lm() echo("kid", $q, lf());
module wrap() { $q = 5; lm(); echo(lf(), lrec(2)); }
wrap();
function t(n, $fn) = n == 0 ? lf() : t(n - 1, $fn + 1);
echo(t(5, 1));
