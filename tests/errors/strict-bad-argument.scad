// A bad argument under --strict.
// args: --strict
// expect-error: 5:1: Unable to convert translate(5) parameter to a vec3 or vec2 of numbers
// expect-exit: 65
translate(5) cube(1);
