// A string doubled 40 times by a recursive function: the memory limit stops it, at the
// innermost call, with the calls that led there.
// args: --max-memory 64
// expect-error: 7:45: out of memory (limit 64 MiB; raise it with --max-memory)
// expect-note: 8:10: called by 'grow'
// expect-exit: 65
function grow(s, n) = n == 0 ? s : let (t = grow(s, n - 1)) str(t, t);
echo(len(grow("ab", 40)));
