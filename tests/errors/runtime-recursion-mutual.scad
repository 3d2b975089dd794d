// Mutual recursion.
// expect-error: 5:17: Recursion detected calling function 'a'
// expect-exit: 65
function a(n) = b(n) + 1;
function b(n) = a(n) + 1;
echo(a(0));
