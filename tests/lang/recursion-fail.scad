// recursion-fail.scad - a self tail call that loops more than 1,000,000 times is OpenSCAD's
// "Recursion detected" error, with its trace.  OpenSCAD exits 0 here; qcsg exits 65 by
// design.
// expect-exit: 65
function r(n) = r(n + 1);
echo("start");
echo(r(0));
