// args-not-given.scad - a builtin module's parameters that the call leaves out read as undef:
// rotate(v=...) alone is the identity, and rotate(a=[10,20]) turns about x and y only.
// (Regression: they once read uninitialised memory.)
rotate(a = [10, 20]) cube();
rotate(v = [1, 0, 0]) cube();
translate() cube();
