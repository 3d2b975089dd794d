// use-nested.scad - use is not transitive (a library's own use is private to it), a
// library's definitions shadow the ones it uses, the main file's shadow a library's, and
// of two libraries defining a name the one used last wins.
use <lib-second.scad>
echo(second_f());
second_m();
echo(lib_g());
function second_f() = "main wins";
echo(second_f());
use <lib-same-a.scad>
use <lib-same-b.scad>
echo(same());
same_m();
