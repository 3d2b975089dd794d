// material-args.scad - material()'s finish arguments: a bad one is a located warning and
// keeps its default; roughness = 0 is taken (the highlight everywhere, as POV-Ray takes it)
// with a warning, since POV-Ray warns of it too and `qcsg compare` would fail on that.
material(phong = -1) sphere(1);
material(diffuse = "a lot") sphere(1);
material(specular = 0.8, roughness = 0) sphere(1);
material(specular = 0.8, roughness = 0.001) sphere(1);
// expect-warning: 4:18: material(phong=...) expects a non-negative number
// expect-warning: 5:20: material(diffuse=...) expects a non-negative number
// expect-warning: 6:38: material(roughness=0) spreads the specular highlight over the whole lit side, and POV-Ray warns "Zero roughness used"; a small roughness such as 0.001 makes the sharpest highlight
