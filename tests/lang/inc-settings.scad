// inc-settings.scad - included by use-and-include.scad: assignments, a function reading
// them, an echo and geometry, all pasted in place.
inc_size = 3;
function inc_area() = inc_size * inc_size;
echo("inc-settings top level", inc_size = inc_size);
sphere(inc_size);
use <lib-nested.scad>
