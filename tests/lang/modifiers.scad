// modifiers.scad - the modifiers * ! # % (reference section 17): * drops a subtree (it is
// not even evaluated), # and % stay as prefixes in the tree (% before #), ! makes its
// subtree the whole result and drops its own # and %, and a second ! warns.  Modifiers on
// user modules, loops, if and echo.
cube(1);
*cube(2);
#cube(3);
%cube(4);
#translate([1, 0, 0]) { cube(5); %sphere(5); }
%union() { #cube(6); }
*union() { echo("disabled: never runs"); cube(7); }
module m() { #children(); }
m() cube(8);
#m() cube(9);
#%cube(10);
%#cube(11);
**cube(12);
#for (i = [0:1]) cube(i + 13);
%if (true) cube(15);
#echo("hl echo") cube(16);
for (i = [0:1]) #cube(i + 17);
