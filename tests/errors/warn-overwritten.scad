// A variable assigned twice in one file.
// expect-warning: 5:1: a was assigned on line 4 but was overwritten
// expect-exit: 0
a = 1;
a = 2;
echo(a);
