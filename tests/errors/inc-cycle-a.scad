// helper of include-cycle.scad
include <inc-cycle-b.scad>
