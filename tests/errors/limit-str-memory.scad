// str() of a long list, under a small limit.
// args: --max-memory 8
// expect-error: 5:1: out of memory (limit 8 MiB; raise it with --max-memory)
// expect-exit: 65
echo(str([for (i = [0:99999]) "abcdefghij"]));
