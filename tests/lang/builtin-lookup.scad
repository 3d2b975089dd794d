// builtin-lookup.scad - lookup(): interpolation, clamping at both ends, unsorted tables,
// equal keys, entries that are not [number, number] pairs, and a key that is not a finite
// number.
echo(lookup(), lookup(1), lookup(1, 2), lookup("a", [[1,2]]), lookup(1, []), lookup(1, [[0, 10], [2, 20]]), lookup(5, [[0, 10], [2, 20]]), lookup(-5, [[0, 10], [2, 20]]));
echo(lookup(1, [[2, 20], [0, 10]]), lookup(1, [[0, 10], [1, 15], [1, 16], [2, 20]]), lookup(1, [[0, 10], "x", [2, 20]]), lookup(1, [[0,"a"],[2,20]]), lookup(1, [[0],[2,20]]), lookup(1,[[0,1,2],[2,3,4]]));
echo(lookup(1, [[0, 10]]), lookup(0/0, [[0, 10], [2, 20]]), lookup(1/0, [[0, 10], [2, 20]]), lookup(1, [[0, [1]], [2, [3]]]), lookup(1, 2, 3));
echo(lookup(1, [[1,5]]), lookup(2, [[1,5],[1,7]]), lookup(0, [[1,5],[1,7]]), lookup(1, [[1,5],[1,7]]), lookup(3, [[0,0],[2,2],[2,4],[4,6]]));
echo(lookup(1, [[0, 1/0], [2, 20]]), lookup(1, [[0/0, 1], [2, 20]]), lookup(1, [[0, 10], [2, 20], [1/0, 5]]), lookup(undef, [[1,2]]), lookup([1], [[1,2]]), lookup(true, [[1,2]]));
echo(lookup(1, [[0, 10], [3, 40], [2, "x"]]), lookup(1, [[0, 10], [2]]), lookup(1, [[0, 10], [2, 20, 30]]), lookup(1, [[0, 10], [2, [20]]]), lookup(1, "ab"));
echo(lookup(0.3, [[0.1, 0.7], [0.9, 0.2]]) == (1 - 0.25) * 0.7 + 0.25 * 0.2, lookup(2.5, [[1, 1], [2, 4], [3, 9], [4, 16]]));
