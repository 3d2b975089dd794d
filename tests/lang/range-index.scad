// range-index.scad - indexing a range gives its begin, step and end (OpenSCAD 2021.01), not
// its elements; other indices give undef.
r = [0 : 2 : 10];
echo(r[0], r[1], r[2], r[3], r[-1], [0 : 10][1], [5 : -1 : 0][1], r[1.5], r["a"]);
for (i = [0 : 2]) echo(i, [1 : 3 : 9][i]);
