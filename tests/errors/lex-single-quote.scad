// Strings are written in double quotes.
// expect-error: 4:6: unexpected single quote (strings are written in double quotes)
// expect-exit: 65
echo('a');
