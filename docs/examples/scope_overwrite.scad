// The last assignment to a name wins, but runs at the place of the first one.
a = 1;
echo(a);             // 2
a = 2;               // warning: a was assigned on line 2 but was overwritten
