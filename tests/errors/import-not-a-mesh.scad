// qcsg imports meshes only: other formats, and a file that is not a string, are errors.
// expect-error: 4:1: import("drawing.dxf"): qcsg imports .stl and .off files only
// expect-exit: 65
import("drawing.dxf");
