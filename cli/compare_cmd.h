/* compare_cmd.h - `qcsg compare`: one scene rendered by qcsg and by POV-Ray, the two 8-bit
 * images measured against each other, and a report (images, HTML page) written to a folder. */
#ifndef QCSG_COMPARE_CMD_H
#define QCSG_COMPARE_CMD_H

#include "csg.h"
#include "render.h"

#include <stdbool.h>

/* The comparison's outputs and thresholds. */
typedef struct CliCompare {
    const char *dir;        /* output folder; NULL: the script's name + ".compare" */
    const char *source;     /* the script, for names and the report */
    bool quiet;
    int max_channels;       /* channels allowed to differ */
    int max_diff;           /* largest channel difference allowed, 0..255 */
    double min_psnr;        /* dB; 0: no limit */
    int max_silhouette;     /* pixels whose object masks may disagree */
} CliCompare;

/* Bit-identical images and silhouettes, no PSNR limit. */
void cli_compare_init(CliCompare *c);

/* Renders s (compiled as w) through cam with qcsg (ro, anti-aliasing off) and, from the
 * exported SDL, with `povray` from PATH; writes the report.  Returns 0 within the thresholds,
 * 1 outside them, or an exit status (64, 65, 70, 74) with the error on stderr and in d. */
int cli_compare_scene(const CliCompare *c, const CsgScene *s, const CsgWorld *w,
                      const RenderCamera *cam, RenderOptions *ro, RenderDiag *d);

#endif
