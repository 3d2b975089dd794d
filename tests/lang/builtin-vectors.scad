// builtin-vectors.scad - norm, cross (3D, 2D, and each bad argument), concat, version and
// the type tests is_undef is_bool is_num is_string is_list is_function, with wrong
// argument counts.
echo(norm(), norm(1), norm([]), norm([3,4]), norm([1,"a"]), norm([3,4],1), norm("ab"), norm([[1]]), norm([1/0, 1]));
echo(cross(), cross([1,2,3]), cross([1,0,0],[0,1,0]), cross([1,2],[3,4]), cross([1,2,3],[1,2]), cross([1,2,"a"],[1,2,3]), cross(1,2), cross([1,2,3,4],[1,2,3,4]), cross([1,0,0],[0,1,0],[1]));
echo(cross([1/0,0,0],[0,1,0]), cross([0/0,0,0],[0,1,0]), cross([1,2],[3,"x"]));
echo(concat(), concat(1), concat([1],[2,3]), concat("ab", [1]), concat([[1]], [2]), concat(undef), concat([1:3]));
echo(version(), version(1), version_num(), version_num(2));
echo(is_undef(), is_undef(undef), is_undef(1), is_undef(1, 2), is_bool(), is_bool(true, 1), is_num(1/0), is_num(0/0), is_num(), is_list([]), is_list([1:2]), is_list(), is_function(), is_function(function(x) x), is_function(1, 2));
echo(is_string(), is_string("a", "b"), is_bool(false), is_num("1"), is_list([1], 1));
