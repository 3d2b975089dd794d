// an assignment as the single child of an if: OpenSCAD's syntax error too.
// expect-error: 4:11: expected a statement after 'if (...)', found an assignment to 'x' (an assignment goes in braces: { x = ...; })
// expect-exit: 65
if (true) x = 1;
