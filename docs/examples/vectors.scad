a = [1, 2, 3];
m = [[1, 0, 0], [0, 2, 0], [0, 0, 3]];
echo(a + [10, 20, 30], a - [1, 1], -a, a * 2, 6 / a);
echo(a * a, m * a, a * m, m * m);      // dot product and matrix products
echo(a[0], a[1.7], a[5], a.x, a.y, a.z, "abc"[1]);
echo(len(a), concat(a, [4, 5], 6), [each a, 9]);
