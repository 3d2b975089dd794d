// helper of use-library-variable.scad and use-cycle.scad
libvar = 10;
function libfn(x) = x * libvar;
