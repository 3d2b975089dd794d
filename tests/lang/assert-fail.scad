// assert-fail.scad - a failed assert stops evaluation: OpenSCAD's error text, with the
// condition re-printed and the message, and a trace naming every call and module on the
// way (functions, user modules, children, for, translate, echo).  OpenSCAD exits 0 here;
// qcsg exits 65 by design.
// expect-exit: 65
function check(n) = assert(n < 3, str("n is ", n)) n;
module row(k) for (i = [0:k]) translate([i, 0, 0]) children();
module cell(n) echo(v = check(n)) cube(1);
echo("before");
row(5) cell($i);
$i = 4;
echo("never");
