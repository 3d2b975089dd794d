// evaluation-order.scad - the order in which OpenSCAD evaluates, made visible with echo()
// prefixes: a binary operator's right operand first, an index before what it indexes, a
// range's begin, end, then step (stopping at the first non-number), call arguments left to
// right; an unknown function's arguments not at all; builtins read their arguments lazily
// (a wrong count evaluates none, a bad first argument can stop the rest; lookup reads a bad
// key twice); is_undef(name) looks the name up without a warning.
function e(tag, v) = echo(tag) v;
echo(e("left", 1) + e("right", 2), e("a", 1) * e("b", 2) - e("c", 3), e("l", 2) ^ e("r", 3));
echo(e("obj", [1, 2])[e("idx", 0)], e("x", 1) < e("y", 2), e("p", 1) == e("q", 1));
echo([e("begin", 0) : e("step", 1) : e("end", 2)], [e("b2", "x") : e("s2", 1) : e("e2", 2)]);
echo([e("b3", 0) : e("s3", "y") : e("e3", 2)], [e("b4", 0) : e("e4", undef)]);
echo(nosuch(e("never", 1)), e("and-left", 0) && e("never", 1), e("or-left", 1) || e("never", 2));
echo(e("cond", true) ? e("then", 1) : e("never", 2), [e("v1", 1), e("v2", 2)], e("f", 1)(e("g", 2)));
echo(sin(e("never", 1), e("never", 2)), pow(e("p1", "a"), e("p2", 2)), lookup(e("key", "a"), e("never", [])));
echo(rands(e("min", "a"), e("never", 1), e("never", 1)), min(e("m1", [1]), e("never", 2)), log(e("b", "x"), e("never", 1)));
echo(cross(e("c1", 1), e("c2", 2)), search(e("n", 1), e("h", [1]), e("r", 1), e("c", 0), e("never", 5)));
echo(is_undef(unset_name), is_undef(unset_name + 1), is_undef($unset), is_num(unset_name));
echo(version_num([1, 2, 3]), version_num([2021, 1]), version_num([2021]), version_num("x"), version(e("never", 1)));
echo(str(e("s1", 1), e("s2", 2)), concat(e("k1", [1]), e("k2", 2)), chr(e("h1", 72), e("h2", 105)));
echo(norm(e("never", 1), e("never", 2)), len(e("never", 1), 2), ord(e("never", "a"), "b"));
echo(max([[1, [0]], [1, 2, 3]]), max([[0/0, 1], [0/0, 2]]), (function(x) x) < (function(x) x), undef >= undef);
