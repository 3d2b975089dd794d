// string-escapes-odd.scad - escapes OpenSCAD drops or replaces: an unknown escape keeps only
// its character, a bad x or u escape keeps its letters, a surrogate or an out-of-range code point
// becomes a space, and a newline inside a string (raw or after a backslash) disappears.
echo("[\q]", "[\x4]", "[\x80]", "[\u12]", "[\ud800]", "[\U110000]", "[\a\z]");
echo("a\
b", "multi
line", "tab\	end");
echo(len("x
y"));
