// A tab before the error: the caret line keeps the tab so it lines up.
// expect-error: 5:8: expected an expression, found ';'
// expect-stderr:       |    	   ^
// expect-exit: 65
x =	1 +;
