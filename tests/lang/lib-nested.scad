// lib-nested.scad - used from inc-settings.scad, which use-and-include.scad includes.
function nested_f() = "nested";
