// paren-comprehension.scad - a comprehension in one pair of parentheses, where OpenSCAD
// 2021.01 takes it: as the body of for, if, else, let and each, and as a vector element
// after the first.  (let (...) x) in parentheses stays an expression operators may follow.
echo([for (i = [0 : 1]) (each [i, i])]);
echo([if (true) (each [1, 2]) else (each [3])]);
echo([if (false) (each [1, 2]) else (for (j = [7 : 8]) j)]);
echo([each (each [1])]);
echo([each (for (i = [0 : 1]) i)]);
echo([for (i = [0 : 1]) (let (b = i) b)]);
echo([for (i = [0 : 1]) (let (b = i) each [b, b])]);
echo([for (i = [0 : 1]) (let (b = i) (each [b]))]);
echo([for (i = [0 : 1]) (if (i) i)]);
echo([for (i = [0 : 1]) (each [i]), 5]);
echo([for (i = [0 : 1]) (let (b = i) b) + 1]);
echo([for (i = [0 : 1]) (let (b = i) b) ? 7 : 8]);
echo([for (i = [0 : 1]) (let (b = i) [b])[0]]);
echo([5, (each [1, 2]), (for (k = [0 : 1]) k * 10)]);
echo([for (i = [0 : 1]) (i) * 2, (function (x) x)(4)]);
echo([for (i = [0 : 2]) (for (j = [0 : i]) if (j != 1) [i, j])]);
