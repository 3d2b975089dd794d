// Nested comprehensions of 10^9 numbers: stopped by the memory limit.
// args: --max-memory 64
// expect-error: 5:5: out of memory (limit 64 MiB; raise it with --max-memory)
// expect-exit: 65
x = [for (i = [0:999]) [for (j = [0:999]) [for (k = [0:999]) k]]];
