// sub/deep/inner.scad - included by sub/outer.scad: its warning names it from the main
// script's folder.
echo(inner = undefined_in_inner);
