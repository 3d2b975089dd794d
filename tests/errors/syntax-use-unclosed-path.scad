// use <file without its '>'.
// expect-error: 4:1: missing '>' after the file name of 'use <...'
// expect-exit: 65
use <x.scad
cube(1);
