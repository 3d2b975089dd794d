// builtin-strings.scad - str, chr and ord: str of every type (nested strings keep quotes),
// chr of numbers, vectors (nested), ranges (at most 9,999 elements, with OpenSCAD's warning
// without a place), invalid code points (0, surrogates, past U+10FFFF: nothing), ord of
// multi-byte characters and every bad call.
echo(chr([[65]]), chr(true), chr([65, "a", 66]), chr(65, [66, 67], [68:69]), chr(1e10), chr(0/0), chr(1/0), chr(127), chr(128));
echo(chr(1114111), chr(57343), chr(57344), chr([70:-1:65]), chr([65:0:66]));
echo(len(chr([1:9999])), len(chr([1:10000])), len(chr([1:10001])),len(chr([1:1000000])), len(chr([1:1:0])), len(chr([5:1])), chr([0/0:1:5]));
echo(ord(), ord(undef), ord([1]), ord("a", "b", "c"), ord(s = "a"), chr(), str(s = 1));
echo(len(), len(1, 2), len([1], [2]), len(undef), len(v = [1]));
echo(str(1/3, -0, 1e-7, [1/0, 0/0]), str("a", ["b", ["c"]]), str(true, false, undef), str([0:2:4]), chr(72, [101, [108, [108]]], 111), ord(chr(128512)));
