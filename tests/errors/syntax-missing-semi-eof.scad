// The last statement lacks its ';' at the end of the file.
// expect-error: 4:9: expected ';' after 'cube(...)', found the end of the file
// expect-exit: 65
#cube(1)