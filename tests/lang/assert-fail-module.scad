// assert-fail-module.scad - a failed assert() statement inside nested modules and an
// if: the error with the message value (a vector), then the trace from the assert outwards.
// OpenSCAD exits 0 here; qcsg exits 65 by design.
// expect-exit: 65
module outer() union() inner(2);
module inner(x) if (x > 1) assert(x == 1, [x, "bad"]);
echo("start");
outer();
echo("never");
