// helper of include-syntax-error.scad: ends inside a call
x = 1;
cube(
