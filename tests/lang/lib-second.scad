// lib-second.scad - a library that uses another (lib-shapes.scad), for use-and-include.scad.
use <lib-shapes.scad>
second_var = "second";
function second_f() = [second_var, lib_f(0)];
function lib_f(x) = "shadowed in lib-second";
module second_m() lib_m(5);
