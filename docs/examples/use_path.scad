// Found through the library path: OPENSCADPATH=lib qcsg check use_path.scad
use <parts.scad>
bolt();
