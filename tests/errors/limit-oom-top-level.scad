// Running out of memory at the top level names the statement being run.
// args: --max-memory 32
// expect-error: 5:5: out of memory (limit 32 MiB; raise it with --max-memory)
// expect-exit: 65
x = [for (i = 0; i >= 0; i = i + 1) [i, i, i]];
