// include-subfolder.scad - a nested include in a subfolder: the echo log names the file
// from the main script's folder (sub/deep/inner.scad), as OpenSCAD does.
include <sub/outer.scad>
echo(main = 1);
