// An unknown colour name.
// expect-stderr: warning: Unable to parse color "nosuch"
// expect-exit: 0
color("nosuch") cube(1);
