// A list comprehension over 10^12 elements: the same warning, an empty list.
// expect-warning: 4:15: Bad range parameter in for statement: too many elements (3567587328)
// expect-exit: 0
x = [for (i = [0:1e12]) i];
echo(len(x));
