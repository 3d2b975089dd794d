// translate() of a number.
// expect-warning: 4:1: Unable to convert translate(5) parameter to a vec3 or vec2 of numbers
// expect-exit: 0
translate(5) cube(1);
