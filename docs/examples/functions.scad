function area(w, h = 2) = w * h;
echo(area(3), area(3, 4), area(h = 5, w = 2), area(h = 5, 2));
echo(hyp(3, 4));                      // functions are hoisted: usable before definition
function hyp(a, b) = sqrt(a * a + b * b);
// one expression, but let() names intermediate values
function stats(v) = let (n = len(v), s = sum(v)) [n, s, s / n];
function sum(v, i = 0) = i < len(v) ? v[i] + sum(v, i + 1) : 0;
echo(stats([2, 4, 9]));
