// indexing.scad - v[i] on vectors, strings and ranges: fractional indices truncate,
// negative, out-of-range, nan, inf and non-number indices give undef silently, as does
// indexing a number, bool, undef or function; .x .y .z on vectors, .begin .step .end on
// ranges, other members undef; nested and chained indexing.
v = [10, 20, 30, [40, [50, 60]]];
echo(v[0], v[1.7], v[2.999], v[3][1][0], v[3][1][1], v[-1], v[4], v[0/0], v[1/0], v[-0.5]);
echo(v["a"], v[true], v[undef], v[[0]], v[[0:1]], v[0][0], 5[0], true[0], undef[0]);
echo(v.x, v.y, v.z, v[3].x, v[3].y.x, v[3].z, [1].x, [1].y, [1, 2].z, [].x);
s = "héllo";
echo(s[0], s[1], s[4], s[5], s[0.5], s[-1], s.x, "abc"[2], "abc"["a"]);
r = [10:5:30];
echo(r[0], r[1], r[4], r[5], r[1.5], r[-1], r.begin, r.step, r.end, r.x, r.foo);
echo([1:3][2], [3:-1:1][2], [0:0.5:1][2], [1:0][0]);
echo(v.foo, s.begin, (5).x, undef.y, (function(x) x).x, v[0].x);
echo([[1, 2], [3, 4]][1][0], [for (i = [0:3]) i * i][2], [[1, 2], [3, 4]][0].y);
m = [[1, 2, 3], [4, 5, 6]];
echo([for (row = m) row[1]], [for (i = [0:1]) m[i][i]], m[1][-1], m[2][0]);
