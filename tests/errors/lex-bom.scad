// A UTF-8 byte order mark at the start of the file is skipped.
// expect-exit: 0
echo(1);
