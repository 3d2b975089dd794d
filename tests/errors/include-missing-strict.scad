// Under --strict the missing include is an error.
// args: --strict
// expect-error: 5:1: Can't open include file 'no-such-file.scad'.
// expect-exit: 65
include <no-such-file.scad>
echo("after");
