echo(str("w=", 1/3, " v=", [1, 2], " ", true, " ", undef));
echo(str(["a", 1.0]), chr(72, 105), chr([65, 66, 67]), ord("A"), ord("é"));
echo(version(), version_num());
echo(is_undef(undef), is_bool(false), is_num(1/0), is_string(""), is_list([]),
     is_function(function () 0));
