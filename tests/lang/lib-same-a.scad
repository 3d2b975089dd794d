// lib-same-a.scad - defines same(), as lib-same-b.scad does, for use-nested.scad.
function same() = "A";
module same_m() echo("module A");
