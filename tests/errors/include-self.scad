// A file that includes itself: one error, no chain of 64 notes.
// expect-error: 4:1: 'include-self.scad' includes itself
// expect-exit: 65
include <include-self.scad>
cube(1);
