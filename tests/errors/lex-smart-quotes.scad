// Typographic quotes from a word processor.
// expect-error: 4:6: unexpected character '“' (U+201C); strings are written in straight double quotes "..."
// expect-exit: 65
echo(“hello”);
