// sub/outer.scad - included by include-subfolder.scad; includes a file of its own folder.
include <deep/inner.scad>
