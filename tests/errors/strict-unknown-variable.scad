// Under --strict a warning is an error, and evaluation stops there.
// args: --strict
// expect-error: 6:6: Ignoring unknown variable 'nosuch'
// expect-stderr: qcsg: note: this is a warning; --strict makes it an error
// expect-exit: 65
echo(nosuch);
echo("not reached");
