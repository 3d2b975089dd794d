r = [0 : 0.25 : 1];
echo(r, [for (x = r) x]);            // both ends included
echo([for (i = [3 : -1 : 0]) i]);    // a negative step counts down
echo(r.begin, r.step, r.end);
echo([each [1 : 3]], len([for (i = [0 : 9]) i]));
