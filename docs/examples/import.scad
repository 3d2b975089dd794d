// Meshes from files, beside the script: STL (ASCII or binary) and OFF.
import("mesh/cube.off");                               // the unit cube, a closed mesh
translate([3, 0, 0]) difference() {                    // a mesh is a solid in CSG
    scale(1.5) import("mesh/octahedron.stl");
    sphere(0.8);
}
translate([6, 0, 0]) import("mesh/octahedron.stl", crease_angle = 120);  // smooth shading
