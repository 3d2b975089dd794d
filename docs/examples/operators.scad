echo(7 / 2, 7 % 3, -7 % 3, 5.5 % 2, 2 ^ 10);
echo(-2 ^ 2, 2 ^ 3 ^ 2, 2 ^ -1);      // ^ binds tighter than unary minus, right to left
echo(1 + 2 * 3, (1 + 2) * 3, 10 - 4 - 3);
echo(1 < 2 && 2 < 3, !(1 == 1) || "x", true ? "yes" : "no");
echo(1 == 1.0, 1 == true, "a" == "a", [1, [2]] == [1, [2]], undef == undef);
echo("B" < "a", [1, 2] < [1, 2, 0], [2] > [1, 5]);
