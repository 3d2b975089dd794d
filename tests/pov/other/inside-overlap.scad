// inside-overlap: the camera inside a solid that overlaps another top-level solid: qcsg's
// camera rays see the top level merged, POV-Ray's union shows the inner surfaces, so the
// two images differ (the exporter warns).  tests/pov/cli.sh uses it to check compare's
// thresholds and exit status 1; it is not part of the bit-identical suite.
camera(eye = [0, 0, 0], center = [1, 0, 0], fov = 60);
light(position = [0.5, 0.5, 0.5]);
material(color = [0.8, 0.8, 0.8]) sphere(5);
material(color = [0.8, 0.2, 0.2]) translate([3, 0, 0]) sphere(1);
