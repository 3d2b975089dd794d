// builtin-rands.scad - rands() with seeds: the sequence is OpenSCAD's (mt19937), and so is
// the seed derived from any number (negative, fractional, huge, inf, nan); counts are
// truncated and made positive; bounds swap; infinite bounds and counts are reset with
// OpenSCAD's warnings.  Unseeded calls are only checked for their length.
echo(rands(), rands(0, 1), rands(0, 1, 2, 3, 4), rands("a", 1, 1), rands(0, 1, "a"), rands(0, 1, 1, "a"), len(rands(0, 1, -1)), rands(0, 1, 0), len(rands(0, 1, 5)));
echo(rands(0, 1, 3, 42), rands(5, 1, 2, 1), rands(0, 10, 2.9, 7), rands(1, 1, 2, 0), rands(0, 1, 1, -1), rands(0, 1, 1, 1.5), rands(0, 1, 1, 4294967296+5), rands(0, 1, 1, 5));
echo(rands(0, 1/0, 1, 1), rands(0/0, 1, 1, 1), rands(0, 1, 1/0, 1), rands(0, 1, 0/0, 1), rands(-1, 1, 3, 123456789));
echo(rands(0, 1, 1, 1e20), rands(0, 1, 1, -1e20), rands(0,1,1,0/0), rands(0,1,1,1/0), rands(0,1,1,true));
vals = [pow(2,30), pow(2,30)+1, pow(2,31)+1, pow(2,31)+2, pow(2,32)+1, 3*pow(2,31), pow(2,34), pow(2,40), pow(2,52), pow(2,53), 1e15, -1, -2, -3, -5, 0.5, 1.5, 2.5, 0.25, 1e20, 1/0, -1/0, 1e-300, 100.7];
for (v = vals) echo(v, rands(0,1,1,v)[0]);
echo(rands(0,1,1,42), rands(0,1,1,7), rands(0,1,1,5), rands(0,1,1,0), rands(0,1,1,1), rands(0,1,1,2), rands(0,1,1,-1), rands(0,1,1,4294967301), rands(0,1,1,4294967296));
