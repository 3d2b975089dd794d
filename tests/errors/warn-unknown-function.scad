// An unknown function gives undef.
// expect-warning: 4:5: Ignoring unknown function 'nosuch'
// expect-exit: 0
x = nosuch(1);
echo(x);
