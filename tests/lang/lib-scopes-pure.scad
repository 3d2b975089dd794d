// lib-scopes-pure.scad - a library for use-scopes.scad whose top level is pure (numbers,
// vectors, pure builtins) but sets $fn, which then holds in its modules over the caller's.
$fn = 50;
sizes = [for (i = [1:3]) i * 2];
r = sqrt(sizes[1]) + len(sizes);
module ball() { echo(ball = [$fn, r]); sphere(r); }
module holder() { echo(holder = $fn); children(); }
