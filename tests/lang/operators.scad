// operators.scad - arithmetic and logic operators and their precedence: ^ (right
// associative, above unary minus), % (fmod), unary + - !, && || with truthiness, ?: nesting,
// chained comparisons, operators on the wrong types ("undefined operation"), and
// equality across types.
echo(2^3, 2^-1, -2^2, 2^3^2, (-8)^(1/3), 0^0, 2^0.5, [1,2]^2, 2^[1], "a"^2, true^2, undef^undef);
echo(7 % 3, -7 % 3, 7 % -3, 5.5 % 2, 1 % 0, 0 % 0, 1e300 % 7, 5 % 1/0, [5] % 2, 5 % [2], [7, 8] % [3]);
echo(1 + 2 * 3 - 4 / 2, (1 + 2) * 3, 10 - 2 - 3, 2 * 3 % 4, 100 / 10 / 5, -3 * -3, - - 3, +3, + - 3, !0, !1, !!3);
echo(1 + undef, undef + undef, undef - 1, undef * undef, undef / 2, undef % 1, -undef, "a" - 1, true + true, true * 2, [1] + 1, 1 + [1], [1] - 1);
echo(1 == 1, 1 == true, undef == 0, undef == undef, [1,2] == [1,2.0], "a" == "a", [] == [], [[]] == [[]], [0:1] == [0:1], 1 != "1", 0/0 == 0/0, 0/0 != 0/0, [0/0] == [0/0]);
echo(true && 1, 0 || "", [] || [0], "x" && undef, !"", ![], ![0], !undef, !(0/0), 1 && 2 && 3, 0 || 0 || 5);
echo(1 < 2 < 3, 1 < 2 == true, 1 == 1 == true, 3 > 2 > 1, (1 < 2) + 1, true ? 1 : 2 ? 3 : 4, false ? 1 : 0 ? 3 : 4, 1 ? 2 : 3, undef ? 1 : 2);
echo((function(x) x) == (function(x) x), (function(x) x) + 1, 1 - (function(x) x), -(function(x) x));
f = function(x) x;
echo(f == f, f != f, [f] == [f]);
echo(1e308 * 10, -1e308 * 10, 1/0 - 1/0, 1/0 * 0, 0 * -1, -0 + 0, 1/-0, 1/(0 * -1), [1/0, -1/0]);
echo(5 - -3, 5 - - -3, 2 ^ - - 2, -2 ^ -2, !true == false, -[1,2] * 2, 2 * -[1, 2], 3 - 2 ^ 2);
