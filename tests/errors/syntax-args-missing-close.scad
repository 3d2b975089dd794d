// An argument list that runs into ';': the note points at its '('.
// expect-error: 5:10: expected ',' or ')', found ';'
// expect-note: 5:5: to match this '('
// expect-exit: 65
cube(1, 2;
sphere(1);
