// scoping.scad - scopes and evaluation order (reference section 4): all assignments of a
// scope run before its instantiations; the last assignment wins but is evaluated at the
// first one's place (with OpenSCAD's warning); a right-hand side sees the outer value in a
// nested scope; if/for/let/module children open scopes, a bare block does not; variables
// are lexical, functions and modules hoisted, with separate namespaces.
echo(b);
b = 5;
a = 1; echo(a); a = 2; echo(a);
c = 14; c = c + 12; echo(c);
i = 1;
union() { i = i + 1; echo(inner_i = i); }
echo(outer_i = i);
if (true) { q = 3; echo(q_in_if = q); }
echo(q_after_if = q);
{ w = 3; }
echo(w_after_block = w);
for (k = [1:2]) { kk = k * 10; echo(kk = kk); }
echo(kk_after_for = kk);
let (z = 9) echo(z_in_let = z);
echo(z_after_let = z);
x = 10;
module show() echo(x_in_module = x);
show();
module shadow(x) echo(param_x = x);
shadow(99);
function fx() = x;
echo(fx());
y = 1;
module m1() { y = 2; m2(); }
module m2() echo(y_in_m2 = y);
m1();
f = function(n) n * 2;
function f(n) = n * 3;
echo(f(1));
module f() echo("module f");
f();
echo(later(2));
function later(n) = n + 100;
hoisted();
module hoisted() echo("hoisted module");
module outer() {
    module inner() echo("inner module");
    function g() = "inner function";
    inner();
    echo(g());
}
outer();
inner();
echo(g());
d = 1;
module order() {
    echo(d_before = d);
    d = 2;
    echo(d_after = d);
}
order();
e = e0 + 1;
e0 = 5;
echo(e = e);
t = 1;
if (true) { t = t + 10; echo(t_if = t); }
for (j = [0]) { t = t + 20; echo(t_for = t); }
echo(t = t);
union() { v = 1; union() { v = v + 1; union() { v = v * 10; echo(v = v); } } }
r1 = 1;
r1 = r1 + 1;
echo(r1 = r1);
module mm() { echo(p = p); p = 2; }
mm();
union() { echo(u = u); u = 5; }
function fl(a) = let (a = a + 1, b = a * 2) [a, b];
echo(fl(1));
echo(let (s = 1, s = s + 1) s);
module args_see_caller(v = x) echo(v = v);
args_see_caller();
module defaults(a = 1, b = a + 1) echo(a = a, b = b);
defaults();
defaults(5);
defaults(b = 0);
echo(let (s = 1, s = s + 1) s, let (t = 1, u = t, t = 5) [t, u], [let (s = 1, s = "x") s]);
module lm() let (s = 1, s = [2]) echo(s);
lm();
