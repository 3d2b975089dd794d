// A missing mesh file is an error at the import() call (OpenSCAD only warns and draws nothing).
// expect-error: 4:5: import("mesh/no-such.stl"): cannot read 'mesh/no-such.stl': No such file or directory
// expect-exit: 65
    import("mesh/no-such.stl");
echo("not reached");
