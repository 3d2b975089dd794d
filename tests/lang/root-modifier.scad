// root-modifier.scad - ! (root): only the first root's subtree is written; a second one
// warns "More than one Root Modifier (!)"; the root may sit inside a module, a loop or a
// transform; its own # and % are dropped, those inside it kept.
cube(1);
module m() !%translate([1, 0, 0]) { %cube(5); #sphere(1); }
m();
cube(6);
!sphere(3);
union() { !cube(3); sphere(); }
