// assert-fail-noargs.scad - assert's parameters are condition and message, bound like any
// call's: an unknown name warns, and a missing condition is an unknown variable and a
// failure whose text has no condition.  OpenSCAD exits 0 here; qcsg exits 65 by design.
// expect-exit: 65
echo("start");
assert(c = false, message = undef);
echo("never");
