// helper of use-cycle.scad
use <lib-cycle-a.scad>
function fb(x) = x + 2;
