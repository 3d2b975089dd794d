// list-comprehensions.scad - every comprehension form (reference section 9): generators
// over ranges, vectors, strings and single values, several variables (first outermost),
// if with and without else, let (sequential), each on vectors, ranges, strings and other
// values, C-style for with several updates, nesting in any order, parenthesised
// elements, comprehension elements mixed with plain ones, and function literals made in
// a loop body (they see the loop variable's last value, as in OpenSCAD).
echo([for (i = [0:4]) i * i], [for (i = [0:2], j = [0:1]) [i, j]]);
echo([for (i = [0:5]) if (i % 2 == 0) i else -i], [for (i = [0:5]) if (i % 2) i]);
echo([for (i = [0:3]) let (s = i * i) each [i, s]], [for (i = 0, s = 0; i < 5; i = i + 1, s = s + i) s]);
echo([each [1, 2], each [3:5], each "ab"], [for (c = "abc") c], [for (x = 5) x], [for (x = undef) x]);
echo([for (x = [1, [2, 3], "s"]) x], [for (x = []) x], [each 5], [each undef], [each []], [each [[1]]]);
echo([0, for (i = [1:2]) i, 3, each [4, 5], if (true) 6, let (a = 7) a]);
echo([for (i = [1:3]) for (j = [1:i]) j], [for (i = [1:3]) if (i > 1) for (j = [1:i]) [i, j]]);
echo([for (i = [0:3]) if (i > 0) if (i < 3) i else "big" else "zero"]);
echo([if (false) 1], [if (true) 1 else 2], [if (0) 1 else 2], [for (i = [1:3]) (i)]);
echo([let (a = 1, b = a + 1, c = b * 2) [a, b, c]], [let (a = 2) for (i = [1:a]) i * a]);
echo([for (i = [0:2]) let (a = i, b = a * 10) if (b > 0) b], [for (a = [1, 2], b = [a, a * 10]) b]);
echo([for (i = 0; i < 3; i = i + 1) for (j = 0; j < i; j = j + 1) [i, j]]);
echo([for (i = 10, j = 0; i > j; i = i - 3, j = j + 1) [i, j]], [for (i = 0; i < 0; i = i + 1) i]);
echo([for (i = [1, 2]) each [for (j = [0:i]) j]], [each [for (i = [1:3]) i * 2]]);
echo([for (i = [0:1]) [for (j = [0:1]) i * 2 + j]], [for (v = [[1, 2], [3, 4]]) each v]);
echo([each for (i = [1:3]) i], [each if (true) [1, 2]], [each let (v = [3]) v]);
echo([for (i = 0, x = 1; i < 4; x = x * 2, i = i + 1) x], [for (i = [0:2]) each [i, -i]]);
echo(len([for (i = [1:1000]) i]), [for (s = ["ab", "c"]) for (ch = s) ch]);
echo([for (i = [0:2]) if (i == 1) each [10, 11] else i]);
v = [for (i = [0:3]) function(x) x + i];
echo([for (f = v) f(10)]);
echo([for (i = [1:3]) echo(i) i], [for (i = [1:2]) assert(i > 0) i * 3]);
v = [for (i = [0:3]) function(x) x + i];
echo([for (f = v) f(10)]);
v2 = [for (i = [0:3]) let (j = i) function(x) x + j];
echo([for (f = v2) f(10)]);
v3 = [for (i = 0; i < 4; i = i + 1) function(x) x + i];
echo([for (f = v3) f(10)]);
v4 = [for (i = [0:1], j = [5:6]) function() [i, j]];
echo([for (f = v4) f()]);
v5 = [for (i = [0:1]) for (j = [5:6]) function() [i, j]];
echo([for (f = v5) f()]);
v6 = [for (i = [0:2]) if (i > 0) function() i];
echo([for (f = v6) f()]);
v7 = [for (i = 0, k = 10; i < 3; i = i + 1, k = k - 1) function() [i, k]];
echo([for (f = v7) f()]);
echo([each true], [each (function() 1)], [each [1:2]], [each for (s = ["ab"]) s], [each for (s = [undef, 1]) s]);
echo([each each [[1, 2]]], [for (x = [1]) each undef]);
