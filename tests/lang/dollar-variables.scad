// dollar-variables.scad - $-variables are dynamically scoped: a callee and the children it
// instantiates see the caller's value; a call can set them as arguments; a module's own
// assignment applies to everything it calls; for, let and if bind them too.  The special
// ones: the command-line defaults of $fn $fa $fs $t $preview $vpr $vpt $vpd $vpf,
// $children and $parent_modules only inside modules, and how primitives read $fn $fa $fs
// (a non-number is 0; $fa and $fs below 0.01 are clamped with a warning).
echo($fn = $fn, $fa = $fa, $fs = $fs, $t = $t, $preview = $preview, $vpr = $vpr, $vpt = $vpt, $vpd = $vpd, $vpf = $vpf);
echo($children, $parent_modules, $undefined_dollar);
$x = 1;
module show() echo(x = $x);
module showy() echo(y = $y);
showy();
showy($y = 4);
module setter() { $x = 2; show(); }
show();
setter();
show($x = 3, $y = 4);
module passes() children();
passes($x = 5) show();
passes() { $x = 6; show(); }
function fx() = $x;
function fset() = let($x = 7) fx();
echo(fx(), fset(), fx($x = 8));
module deep() { $x = 9; passes() show(); }
deep();
module lex() { $x = 10; module innerlex() echo(inner_x = $x); innerlex(); }
lex();
union() { $x = 11; show(); }
show();
for ($x = [12, 13]) show();
let ($x = 14) show();
if (true) { $x = 15; show(); }
$fn = 3;
sphere(1);
sphere(1, $fn = 5);
module frag() sphere(2);
frag($fn = 6);
module frag2() { $fn = 8; sphere(3); cylinder(); }
frag2();
sphere(1, $fa = 5, $fs = 0.5);
sphere(1, $fn = 0);
cylinder(h = 1, r = 1, $fn = 1e10);
sphere(1, $fn = "x");
sphere(1, $fa = 0.001, $fs = 0.001);
sphere(1, $fa = undef);
