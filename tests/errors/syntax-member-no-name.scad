// v. with no member name.
// expect-error: 4:7: expected a member name after '.', found ';'
// expect-exit: 65
x = v.;
