// truthiness.scad - what counts as true in if, ?:, !, && and ||: false, 0, -0, "", [] and
// undef are false; nan, inf, "0", " ", [0], [undef], [[]], every range and every function
// are true.  Also && and || return bools and short-circuit (the right side is not evaluated).
vals = [false, true, 0, -0, 1, -1, 0/0, 1/0, "", "0", " ", [], [0], [undef], [[]], undef];
echo([for (v = vals) v ? 1 : 0]);
echo([for (v = vals) !v]);
echo([for (v = vals) v && true], [for (v = vals) v || false]);
echo([0:0] ? 1 : 0, [1:0:1] ? 1 : 0, [5:1:1] ? 1 : 0, (function() 0) ? 1 : 0);
for (v = vals) if (v) echo(truthy = v); else echo(falsy = v);
echo(false && nosuch, true || nosuch, 0 && f(), 1 || f());
echo(true && nosuch);
echo(false || [1]);
echo(1 && 2, 0 || 0, "a" && "b", !!"x", !(1 && 0), 1 && 0 || 1, 0 || 1 && 0);
x = undef;
if (x) echo("x true"); else echo("x false");
if (!x) echo("not x");
echo(len([for (v = vals) if (v) v]));
