// sub/ow-first.scad - included first by overwrite-files.scad.
ow_other = 1;
ow_lib = 1;
