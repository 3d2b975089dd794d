// function without a name.
// expect-error: 4:10: expected a function name after 'function', found '('
// expect-exit: 65
function () = 1;
