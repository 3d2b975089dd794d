// lib-scopes-warn.scad - a library for use-scopes.scad whose top level looks pure but warns,
// so its warning repeats on every call; its modules still see their caller's $-variables.
w = "x" + 1;
module warned() echo(warned = [$fn, $caller]);
