// empty-slots.scad - OpenSCAD's lists take empty slots: several commas between items count
// as one, vectors may end in commas, and arguments and parameters may start with them.
echo(,1);
echo(1,,2);
echo([1,], [,], [1,,2], [1,,], [[1,,2],[3,,,]]);
module m(a,,b) echo(a, b);
m(1,,2);
module n(,a,) echo(a);
n(3);
function g(,a) = a;
echo(g(,4));
echo(let(a = 1,, b = 2) a + b, let(, c = 5) c);
for (i = [1],, j = [2]) echo(i, j);
echo([for (i = [1],, j = [2]) [i, j]]);
cube(1,, center = true);
