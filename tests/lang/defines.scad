// defines.scad - -D name=expr acts as an assignment appended to the main file: a name the
// file assigns takes the -D value at its first assignment, without a warning; a name it
// never assigns is unknown to the file's own assignments (they come first) but known to
// every instantiation, since all assignments run before them.  A -D value may be any
// expression and may use the file's variables and the other -D names.
// args: -D N=16 -D M=N*2 -D name="s" -D v=[1,2,3] -D $fn=7 -D late=base+1 -D flag=true
base = 100;
N = 8;
M = N * 3;
echo(N = N, M = M, name = name, v = v, fn = $fn, late = late, flag = flag);
early = late;
echo(early = early);
sphere(1);
