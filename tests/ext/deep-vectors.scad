// deep-vectors.scad - vectors nested 100,000 deep (the limit, section 22) work in every
// recursive operation: arithmetic (which overflowed the C stack at a million), comparison
// and min/max (which took time doubling with every level: 2^100000 steps), printing.
// expect-echo: 100000, 99999
// expect-echo: true, false, true, false
// expect-echo: true
// expect-echo: true
// expect-echo: 200005
function nest(n, acc = []) = n == 0 ? acc : nest(n - 1, [acc]);
function depth(v, d = 0) = v == [] ? d : depth(v[0], d + 1);
a = nest(100000);
b = nest(99999);
echo(depth(a), depth(b));
echo(b < a, a < b, a >= b, a == b);
echo(-a * 2 + a / 3 == a);
c = nest(99998);
echo(max([b, c]) == b && min([b, c]) == c);
echo(len(str(a)) + len(str([5])));
