// comparison.scad - < <= > >= and == != on every type: numbers (nan is unordered), strings
// by code point, bools, ranges (begin, then step, then end), vectors lexicographically
// (shorter first, nan elements passed over, <= as the negation of >), and mixed types,
// which are undefined with a warning, including undef against undef.
echo(1 < 2, 2 <= 2, 3 > 2, 2 >= 3, 0/0 < 1, 0/0 >= 0/0, 0/0 <= 0/0, 1/0 > 1e308, -1/0 < -1e308);
echo("b" > "a", "b" >= "b", "B" < "a", "é" > "z", "" < "a", "abc" < "abd", "ab" <= "a");
echo(true > false, true >= true, false < true, false <= false, true < true);
echo([0:2] < [0:3], [0:3] < [0:2], [1:3] < [0:5], [0:2:4] < [0:1:4], [0:2] <= [0:2], [0:2] > [0:1], [0:1:2] >= [0:2:2]);
echo([0:5:5] < [0:1:6], [0:1:6] < [0:5:5], [1:0:1] < [1:0:1], [0:1] >= [0:1], [0:1] > [0:1]);
echo([1,2] < [1,2,0], [2] > [1,5], [] < [1], [1] < [], ["a"] < ["b"], [1, [2]] < [1, [3]], [0/0] < [1], [1] < [0/0]);
echo([0/0] <= [0/0], [1] <= [1], [1,2] <= [1,3], [1] >= [0/0], [1,"a"] <= [1,"a"], [1, "a"] < [2, 3], [1, 2] <= [1], [1] <= [1, 2]);
echo([[1]] < [[2]], [[1, 2]] < [[1, 2, 3]], [true] < [false], ["a", 1] < ["a", 2], [[]] < [[0]]);
echo(1 < "a", "a" < 1, [1] < 1, true < 1, undef < 1, 1 <= undef, (function(x) x) < 1, [0:2] < [1, 2]);
echo(undef < undef, undef <= undef, undef > undef, undef >= undef, 1 > "a", "a" >= [1]);
echo(1 == 1, 1 == true, undef == 0, undef == undef, [1,2] == [1,2.0], "a" == "a", [] == [], [[]] == [[]]);
echo([0:1] == [0:1], [0:1] == [0:1:1], [0:1] != [0:2], 1 != "1", 0/0 == 0/0, 0/0 != 0/0, [0/0] == [0/0], [undef] == [undef]);
echo([1, [2, "x"]] == [1, [2, "x"]], [1] == [1, 1], "1" == 1, false == 0, true != 1, [] == "", [] == undef);
f = function(x) x;
echo(f == f, f != f, [f] == [f], (function(x) x) == (function(x) x), f == 1);
