// helper of include-runtime-error.scad
assert(false, "from the include");
