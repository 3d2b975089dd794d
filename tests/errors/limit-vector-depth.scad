// Vectors nest at most 100,000 deep (every recursive operation on values then fits the
// evaluator's stack; OpenSCAD crashes on arithmetic with vectors a million deep): one more
// level is a located error, not a crash.
// expect-error: 7:10: vectors nested more than 100000 deep
// expect-exit: 65
function nest(n, acc = []) = n == 0 ? acc : nest(n - 1, [acc]);
echo(len(nest(100001)));
