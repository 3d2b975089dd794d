// lib-same-b.scad - defines same(), as lib-same-a.scad does, for use-nested.scad.
function same() = "B";
module same_m() echo("module B");
