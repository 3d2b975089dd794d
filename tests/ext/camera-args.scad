// camera-args.scad - a field of view outside (0, 180) degrees, or an orthographic height
// that is not a positive number, is warned about at its argument (rendering then stops on
// the field of view, with no place of its own to name).
// expect-warning: 7:25: camera(fov=...) must be between 0 and 180 degrees
// expect-warning: 8:44: camera(height=...) must be a positive number; the height follows from the distance and fov
// expect-warning: 8:1: more than one camera: the last one is used
camera(eye=[5,0,0], fov=0);
camera(eye=[5,0,0], projection="o", height=-2);
sphere(1);
