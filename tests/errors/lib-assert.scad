// helper of use-runtime-error-trace.scad
function positive(x) = assert(x > 0, "x must be positive") x;
