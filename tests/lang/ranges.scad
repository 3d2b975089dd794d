// ranges.scad - ranges as values and in loops (reference section 8): both ends included,
// printing with the step, [b:e] with b > e swapped (DEPRECATED), a wrong-way step empty
// and warned when the range is made, step 0, nan and infinite parts, floating steps that
// land just short of the end, the element limits of comprehensions (999,999) and module
// for (9,999), the count OpenSCAD computes for absurd ranges, and the wrong-way warning,
// given only for ranges written with number literals.
echo("a");
r = [1:1:0];
echo("b", r, [for (i = r) i]);
for (i = r) echo(i);
echo([for (i = [0/0:1:3]) i], [for (i = [0:1:0/0]) i], [for (i = [0:0/0:3]) i]);
for (i = [0/0:1:3]) echo(i);
echo([for (i = [0:1:1/0]) i]);
for (i = [0:1:1/0]) echo(i);
echo([for (i = [1/0:1:1/0]) i], [for (i = [-1/0:1:0]) i]);
echo([for (i = [0:0]) i], [for (i = [0:-1:-3]) i], [for (i = [0:0.1:0.3]) i], [for (i = [1:-1:3]) i]);
echo([for (i = [0:1e-300:1]) i]);
echo(len([for (i = [0:999998]) i]));
echo(len([for (i = [0:999999]) i]));
echo([for (i = [0:0.25:1]) i], [each [0:2]], [each [2:-1:0]], [for (i = [3:1]) i]);
x = [0:2:7];
echo(x, x.begin, x.step, x.end, [0:3], [1.5:0.5:3], [0:-1], is_list(x), len(x));
echo(["a":1:3], [0:"b"], [undef:1], [0:true:3], [for (i = [0:"x"]) i]);
echo([-0:0], [1e10:1e10+2], [0.1:0.1:0.5], len([for (i = [0.1:0.1:0.5]) i]));
echo(len([for (i = [0:1:1e10]) i]));
echo([for (i = [0:1:pow(2, 32) + 5]) i]);
echo([for (i = [0:1/0:5]) i], [for (i = [0:-1/0:-5]) i], [for (i = [5:1/0:0]) i]);
echo(1, [5:1/0:0], [0:-1/0:5], [1/0:1:0], [0:-1:-1/0], [5:1e300:0], [5:1:4]);
echo([for (i = [0:0.1:1]) i][10] == 1, [for (i = [0:0.1:1]) i][3] == 0.1 * 3);
echo([1:0:0], [for (i = [1:0:1]) i], [for (i = [1:0:2]) i]);
for (i = [1:0:1]) echo("never");
n = 0;
for (i = [0:9998]) if (i == 9998) echo(last = i);
for (i = [0:9999]) echo("never: too many");
for (i = [0:0.5:2], j = [2:-1:1]) echo(i, j);
// the direction warning is only for ranges written with number literals
ra = 1;
rb = [ra:1:0];
rc = [-1:1:-2];
rd = [1:1:0+0];
re = [1:ra:0];
rf = [(1):1:0];
rg = [1:-ra:2];
rh = [ra+4:1];
ri = [1:+1:0];
function rsum(v) = len(v) == 0 ? 0 : v[0] + rsum([for (i = [1:1:len(v)-1]) v[i]]);
echo(rsum([1, 2, 3, 4, 5]), rb, rd, re, rg, rh);
