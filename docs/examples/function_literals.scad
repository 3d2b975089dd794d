double = function (x) x * 2;
echo(double(21), double);
function adder(n) = function (x) x + n;     // captures n
add5 = adder(5);
echo(add5(1), adder(10)(1));
function map(f, v) = [for (x = v) f(x)];
echo(map(function (x) x * x, [1, 2, 3]));
echo((function (a, b = 1) a - b)(10));
