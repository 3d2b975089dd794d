// strings.scad - string literals, escapes (\n \t \r \" \\ \x \u \U and their limits),
// UTF-8 code points in len, indexing, iteration and comparison, and how echo and str
// quote (inner quotes are not escaped).
echo("plain", "a\"b", "back\\slash", "tab\there", "cr\rx", "nl\nnext");
echo("\x41\x7f\x01", "\x00z", "\u00e9\u263A", "\U01F600", "\x7F", "\x0A|", "\uD7FF", "\uE000", "\U10FFFF");
s = "héllo wörld ☺";
echo(s, len(s), s[1], s[12], s[13], s[-1], s[1.5]);
echo(len(""), len("abc"), len("\U01F600x"), "" == "", "a" < "b", "B" < "a", "ab" < "abc");
echo("abc" == "abc", "abc" != "abd", "é" > "z", "a" >= "a", "b" <= "a");
echo([for (c = "añb") c], [each "xyz"], [for (c = "") c]);
echo(str("v=", 1/3, [1, 2], true, undef, "s"), str(["a", 1.0]), str(), str(""));
echo(str("a", "b", "c"), str(1, 2, 3), str([["x"], "y"]), str("q\"q"));
echo("a" + "b", "a" * 2, -"a");
echo(chr(65, 66), chr([72, 105]), chr(0), chr(233), chr(9786), chr(128512), ord("A"), ord("é"));
echo(ord("☺"), ord(""), ord("abc"), ord(65), ord(), ord("a", "b"));
echo(chr(-1), chr(1114112), chr(55296), chr("a"), chr(undef), chr([65:70]), chr(65.7));
echo(is_string("x"), is_string(1), is_string(["x"]), is_string(undef));
