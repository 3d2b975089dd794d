n = 42; b = true; s = "text"; v = [1, "two", [3]]; r = [0 : 2 : 10];
f = function (x) x + 1; u = undef;
echo(is_num(n), is_bool(b), is_string(s), is_list(v), is_list(r), is_function(f), is_undef(u));
// falsy: false, 0, "", [] and undef; everything else is truthy
echo([for (x = [false, 0, "", [], undef, "0", [0], 0/0, r]) x ? "T" : "F"]);
echo(1/3, 123456, 1234567, 0.00001, 0.000001, 1/0, -1/0, 0/0, -0);
echo(r, f, v, str(s, n));
