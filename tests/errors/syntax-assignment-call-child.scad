// an assignment as the single child of a module call: OpenSCAD's syntax error too.
// expect-error: 4:22: expected ';' after 'translate(...)', found an assignment to 'x' (an assignment goes in braces: { x = ...; })
// expect-exit: 65
translate([1, 0, 0]) x = 2;
