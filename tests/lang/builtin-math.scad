// builtin-math.scad - abs sign floor ceil round sqrt exp ln log pow min max: values at the
// edges (inf, nan, -0, halves) and every kind of bad call: wrong count ("number of
// parameters does not match") and wrong type ("parameter could not be converted").
// min and max of one vector compare its elements, whatever their type.
echo(abs(), abs("a"), abs(1,2), abs(-3), abs([1]));
echo(sign(), sign("a"), sign(1,2), sign(-3), sign(0), sign(-0), sign(0/0));
echo(floor(), floor("a"), floor(1,2), floor(-3.5), floor(1/0));
echo(ceil(), ceil("a"), ceil(1,2), ceil(-3.5));
echo(round(), round("a"), round(1,2), round(-2.5), round(2.5), round(0.49999999999999994), round(-0.5));
echo(sqrt(), sqrt("a"), sqrt(1,2), sqrt(-1), sqrt(2));
echo(exp(), exp("a"), exp(1,2), exp(1), exp(-1/0));
echo(ln(), ln("a"), ln(1,2), ln(0), ln(-1), ln(10));
echo(log(), log("a"), log(1,2,3), log(100), log(2, 8), log("a", 8), log(2, "a"), log(0), log(1, 5));
echo(pow(), pow(2), pow("a", 2), pow(2, "a"), pow(2, 10), pow(-8, 1/3), pow(0, 0), pow(2, 3, 4));
echo(min(), max(), min(1), max(1), min(3, 1, 2), max(3, 1, 2), min([3, 1, 2]), max([3, 1, 2]));
echo(min([]), max([]), min(["a", 2, 1]), max(["a", "b"]), min("a", 1), max(1, "a"), min([1, 2], 3));
echo(min(1/0, 0/0), max(0/0, 1), min(0/0, 1), max([0/0, 1]), min([1, 0/0]), min(undef), max([[1], 2]));
echo(min(1, [2]), max([1, 2], [3, 4]), min(true, 1), max([true, 5]));
echo(floor(2.5), ceil(2.1), round(1.4999), sqrt(16), exp(0), ln(1), log(1000), log(10, 0.01), pow(2, -2), pow(4, 0.5));
