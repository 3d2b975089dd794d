// PENDING (lang/value.c, lang/eval.c): running out of memory at the top level names no
// place ("qcsg: error: out of memory"); it should point at the expression.
// args: --max-memory 32
// expect-error: 6:5: out of memory (limit 32 MiB; raise it with --max-memory)
// expect-exit: 65
x = [for (i = 0; i >= 0; i = i + 1) [i, i, i]];
