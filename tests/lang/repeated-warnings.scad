// repeated-warnings.scad - an identical warning (same text, same line) shows at most five times
// in a row; ECHO and DEPRECATED lines do not break the run, another warning does; a
// DEPRECATED message shows once per place.
for (i = [0:6]) echo(1 + "a");
for (i = [0:6]) { x = 1 + "a"; y = [3:1]; }
echo(zz); echo(zz);
for (i = [0:6]) { p = 1 + "a"; q = true + 1; }
