// Comments: to the end of the line, or /* across
//    lines */ like this.
2d = 5;             // a name may start with a digit ...
x_1 = 0x10;         // ... so 0x10 is a name too (undefined here), not hex
echo(2d, x_1);
echo(1, .5, 1., 1e3, 1.5E-2);
echo(len("héllo"), "tab:\t|", "\x41\u00e9\U01F600");
echo([1, 2, 3,]);   // a trailing comma is allowed in a vector
