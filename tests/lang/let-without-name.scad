// let's values without a name (the expression, the comprehension element, the module):
// OpenSCAD warns of each, showing its value, after evaluating it.
echo(let(1 + 1, "s", [1, 2]) 5);
echo([for (i = [0:0]) let(1 + 2) i]);
module m() let(a = 1, 7) cube(a);
m();
for (3) cube(1);
echo(let(x) 1);
function f(a) = let(1) a;
echo(f(2));
x = let(2, b = 3) b;
echo(x);
y = [for (i = [0:1]) let(4) i];
echo(y);
module mm() let(5) cube(1);
mm();
