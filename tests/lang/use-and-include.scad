// use-and-include.scad - include pastes a file in place (its assignments, echoes and
// geometry run; the main file may override its variables, also for its functions); use
// imports only functions and modules, which still see their own file's variables, while
// the library's variables stay hidden and its top level never runs.
include <inc-settings.scad>
use <lib-shapes.scad>
echo(inc_size = inc_size, area = inc_area());
inc_size = 4;
echo(lib_f(1), lib_g(), libvar);
lib_m(2);
lib_kids() sphere(1);
libvar = 99;
echo(lib_f(1));
echo(nested_f());
echo("end");
