// helper of use-syntax-error.scad
module libmod() { cube( }
