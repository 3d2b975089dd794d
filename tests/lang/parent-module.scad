// parent-module.scad - parent_module(n) and $parent_modules: the user-module stack seen
// from module bodies and from children(), outside any module, and every bad index.
module a() { echo(pm0 = parent_module(0), pm1 = parent_module(1), pm2 = parent_module(2), n = $parent_modules, pm = parent_module()); children(); }
module b() { a() echo(inner = parent_module(0), n = $parent_modules, p1 = parent_module(1)); }
b();
echo(top = parent_module(0), n = $parent_modules);
a();
module c() echo(parent_module(-1), parent_module("x"), parent_module(0.5), parent_module(1.5), parent_module(1, 2), parent_module(undef), parent_module(1/0));
c();
translate([1,0,0]) a();
union() { a(); }
module d() { for (i = [0:1]) a(); let (x = 1) a(); if (true) a(); echo() a(); }
d();
module c2() {
echo(1, parent_module(-1));
echo(2, parent_module("x"));
echo(3, parent_module(0.5));
echo(4, parent_module(1.5));
echo(5, parent_module(1, 2));
echo(6, parent_module(undef));
echo(7, parent_module(1/0));
echo(8, parent_module(0.99999));
echo(9, parent_module(-0.5));
echo(10, parent_module(true));
echo(11, parent_module(1e10));
echo(12, parent_module(-1/0));
echo(13, parent_module(0/0));
echo(14, parent_module(x=0));
}
c2();
