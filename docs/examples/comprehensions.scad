echo([for (i = [0 : 4]) i * i]);
echo([for (i = [0 : 2], j = [0 : 1]) [i, j]]);           // first variable outermost
echo([for (i = [0 : 5]) if (i % 2 == 0) i else -i]);
echo([for (i = [0 : 3]) let (s = i * i) each [i, s]]);
echo([for (i = 0, s = 0; i < 5; i = i + 1, s = s + i) s]);  // C-style
echo([each [1, 2], each [3 : 5], each "ab"]);
echo([for (c = "abc") c], [for (x = [1, 2, 3]) if (x > 1) for (y = [0, 1]) x + y]);
