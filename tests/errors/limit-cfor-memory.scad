// A C-style for that never ends and keeps what it makes: stopped by the memory limit.
// args: --max-memory 32
// expect-error: 5:5: out of memory (limit 32 MiB; raise it with --max-memory)
// expect-exit: 65
x = [for (i = 0; i >= 0; i = i + 1) [i, i, i]];
echo("not reached");
