// helper of include-cycle.scad
include <inc-cycle-a.scad>
