/* render_cmd.h - the `qcsg render` command of the driver: script -> scene (lang) -> world
 * (csg) -> image (render), with OpenSCAD's camera options and POV-Ray-style statistics. */
#ifndef QCSG_RENDER_CMD_H
#define QCSG_RENDER_CMD_H

#include <stdbool.h>

/* True when the command line asks for an image: argv[1] is "render", or there is no command
 * (check, dump) and -o names a .png or .ppm file. */
bool cli_render_wanted(int argc, char **argv);

/* Runs the render command on argv[0..argc): argv[0] is "render", or the first argument of
 * `qcsg FILE -o OUT.png ...`.  Returns the exit status (0, 64 usage, 65 scene, 70 internal,
 * 74 I/O); prints diagnostics to stderr, ECHO lines to stdout. */
int cli_render_main(int argc, char **argv);

#endif
