// builtin-trig.scad - sin cos tan asin acos atan atan2 in degrees: exact values at multiples
// of 30 and 45 degrees, reduction of large and negative angles, inf and nan, and bad
// arguments (wrong type, wrong count), which give undef.
echo([for (a = [-360:30:360]) sin(a)]);
echo([for (a = [-360:30:360]) cos(a)]);
echo([for (a = [-360:45:360]) tan(a)]);
echo([for (a = [0:15:180]) [sin(a), cos(a)]]);
echo(sin(1e10), cos(1e10), sin(720.5), cos(-720.5), tan(89.999), tan(-90), tan(270), tan(450));
echo(sin(1/0), cos(-1/0), tan(0/0), sin(0.1), cos(0.1), tan(0.1), sin(-0), tan(-0));
echo(asin(0.5), asin(1), asin(-1), asin(2), acos(0.5), acos(-1), acos(2), acos(1));
echo(atan(1), atan(-1), atan(1/0), atan(-1/0), atan(0/0), atan(1e10));
echo(atan2(1, 1), atan2(1, 0), atan2(0, -1), atan2(-1, -1), atan2(0, 0), atan2(-0, -1));
echo(atan2(1/0, 1/0), atan2(3, 4), atan2(y = 1, x = 2));
echo(sin(), sin("a"), sin(1, 2), sin([30]), sin(undef), sin(true));
echo(cos(), cos("a"), tan([1]), asin("x"), acos(), atan(undef), atan2(1), atan2("a", 1));
echo(atan2(1, 2, 3), atan2([1], [2]));
echo(sin(30) == 0.5, cos(60) == 0.5, sin(45) == cos(45), tan(45) == 1, sin(180) == 0);
