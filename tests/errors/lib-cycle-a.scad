// helper of use-cycle.scad
use <lib-cycle-b.scad>
function fa(x) = x + 1;
