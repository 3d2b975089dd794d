// include and use are plain names where no <file> follows: this is fine.
// expect-exit: 0
include = 3;
echo(include);
