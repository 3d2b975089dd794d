/* render_cmd.c - `qcsg render SCENE -o OUT.png`: the driver's image command.  Parses the
 * options (POV-Ray's -W/-H, OpenSCAD's --imgsize, --camera, --viewall, --autocenter,
 * --projection), runs the script (lang), compiles the world (csg), resolves the camera,
 * renders with a progress bar on a terminal, writes the images atomically, and prints
 * POV-Ray-style statistics on request.  The only place where lang/ and render/ meet. */
#include "render_cmd.h"

#include "cli.h"
#include "compare_cmd.h"

#include "csg.h"
#include "lang.h"
#include "render.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static const char usage[] =
    "usage: qcsg render FILE -o OUT.png|OUT.ppm [options]\n"
    "       qcsg FILE -o OUT.png|OUT.ppm [options]\n"
    "\n"
    "image:\n"
    "  -o FILE              the picture (.png: 8-bit PNG as POV-Ray writes it; .ppm)\n"
    "  -W N, -H N           width and height in pixels (default 512x512, as OpenSCAD)\n"
    "  --imgsize=W,H        the same, OpenSCAD's way\n"
    "  --depth FILE         also write the depth of the first surface (grey, near white)\n"
    "  --normals FILE       also write its normals (rgb = (n+1)/2)\n"
    "  --ids FILE           also write which object each pixel sees\n"
    "camera (OpenSCAD's options; default: the scene's camera(), else OpenSCAD's view):\n"
    "  --camera=tx,ty,tz,rx,ry,rz,d   gimbal: centre, rotation (degrees), distance\n"
    "  --camera=ex,ey,ez,cx,cy,cz     from eye towards centre, +Z up\n"
    "  --viewall            fit the distance to the scene's bounds\n"
    "  --autocenter         centre the view on the scene's bounds\n"
    "  --projection=o|p     orthographic or perspective\n"
    "tracing:\n"
    "  --threads N          worker threads (default: every core); the image is the same\n"
    "  --aa=off|grid|adaptive   anti-aliasing (default off: one ray per pixel centre)\n"
    "  --aa-samples N       samples per side for grid and adaptive (default 3)\n"
    "  --aa-threshold T     adaptive: colour difference that triggers samples (default 0.1)\n"
    "  --max-trace-level N  POV-Ray's max_trace_level (default 5)\n"
    "script:\n"
    "  -D name=value        define a variable, as OpenSCAD's -D (repeatable)\n"
    "  --strict             treat warnings as errors\n"
    "  --max-memory MIB     limit the evaluator's memory\n"
    "  --max-depth N        limit nested calls (default 100000)\n"
    "  --max-nodes N        limit the scene's solids (default 50000000)\n"
    "output:\n"
    "  -q, --quiet          no ECHO lines and no progress bar\n"
    "  --stats              print render statistics (POV-Ray's layout) on stderr\n"
    "  -h, --help           show this help\n";

static const char pov_usage[] =
    "usage: qcsg pov FILE [-o OUT.pov] [options]\n"
    "\n"
    "Writes the scene as POV-Ray 3.7 SDL that renders the picture 'qcsg render' renders\n"
    "(see docs/pov.md): the camera for a W x H image, the lights and colours qcsg uses.\n"
    "  -o FILE              the .pov file (default: standard output)\n"
    "  -W N, -H N, --imgsize=W,H   the image the camera is framed for (default 512x512)\n"
    "  --camera=..., --viewall, --autocenter, --projection=o|p   as 'qcsg render'\n"
    "  --max-trace-level N  POV-Ray's max_trace_level (default 5)\n"
    "  -D name=value, --strict, --max-memory MIB, --max-depth N, --max-nodes N, -q\n"
    "                       as 'qcsg render'\n";

static const char compare_usage[] =
    "usage: qcsg compare FILE [-o DIR] [options]\n"
    "\n"
    "Renders the scene with qcsg and with POV-Ray ('povray' from PATH) at the same size\n"
    "without anti-aliasing, and reports how the two 8-bit images differ.  Writes to DIR\n"
    "(default FILE's name + '.compare'): qcsg.png, povray.png, diff.png (differences x32),\n"
    "scene.pov and index.html (the three side by side, with the numbers).\n"
    "Exit 0 when every threshold holds, 1 when one does not.\n"
    "  -W N, -H N, --imgsize=W,H   image size (default 512x512)\n"
    "  --camera=..., --viewall, --autocenter, --projection=o|p   as 'qcsg render'\n"
    "  --max-trace-level N  max_trace_level for both (default 5)\n"
    "  --threads N          qcsg's threads (default: every core)\n"
    "thresholds (default: bit-identical images and silhouettes):\n"
    "  --max-channels N     channels (pixel x r,g,b) allowed to differ (default 0)\n"
    "  --max-diff N         largest allowed channel difference, 0-255 (default 0)\n"
    "  --min-psnr DB        smallest allowed PSNR in dB (default: no limit)\n"
    "  --max-silhouette N   pixels whose object masks may disagree (default 0)\n"
    "  -D name=value, --strict, --max-memory MIB, --max-depth N, --max-nodes N, -q\n"
    "                       as 'qcsg render'\n";

enum { MAX_THREADS = 1024, MAX_LIB = 255 };
enum { MODE_RENDER, MODE_POV, MODE_COMPARE };

typedef struct Cmd {
    const char *file, *out, *depth, *normals, *ids;
    const char **defines;
    size_t ndef;
    size_t mem_mib;
    size_t max_depth, max_nodes;  /* 0: lang's defaults */
    bool strict, quiet, stats, help;
    RenderOptions ro;
    RenderView view;
    const char *where;  /* what render messages are about: "qcsg", then the script */
    const CsgScene *scene;  /* the script's, once run: where its nodes were written */
    int mode;           /* MODE_*: render, pov or compare */
    CliCompare cmp;     /* compare's thresholds */
    bool cmp_given;     /* a threshold option was given */
} Cmd;

/* The images a render writes, ORDER: the picture, depth, normals, ids (NULL: not asked). */
enum { OUTPUTS = 4 };
/* Does the folder of path p (up to its last '/', else ".") exist?  Fills *st with it. */
static bool folder_stat(const char *p, struct stat *st)
{
    const char *slash = strrchr(p, '/');
    if (!slash)
        return stat(".", st) == 0;
    size_t n = slash == p ? 1 : (size_t)(slash - p);
    char *dir = malloc(n + 1);
    if (!dir)
        return false;
    memcpy(dir, p, n);
    dir[n] = '\0';
    bool ok = stat(dir, st) == 0;
    free(dir);
    return ok;
}

/* Do paths a and b name one file: the same text, one existing file (x.png and ./x.png, or
 * a link), or the same name in one folder? */
static bool same_file(const char *a, const char *b)
{
    if (!strcmp(a, b))
        return true;
    struct stat sa, sb;
    if (stat(a, &sa) == 0 && stat(b, &sb) == 0)
        return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    const char *na = strrchr(a, '/'), *nb = strrchr(b, '/');
    if (strcmp(na ? na + 1 : a, nb ? nb + 1 : b))
        return false;
    return folder_stat(a, &sa) && folder_stat(b, &sb) && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

static void outputs_of(const Cmd *c, const char *outs[OUTPUTS])
{
    outs[0] = c->out;
    outs[1] = c->depth;
    outs[2] = c->normals;
    outs[3] = c->ids;
}

static int usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    cli_vusage_error("qcsg render|pov|compare --help", fmt, ap);
    va_end(ap);
    return RENDER_EX_USAGE;
}

static bool takes_value(const char *a)
{
    static const char *const v[] = {"-o", "-D", "--max-memory", "--max-depth", "--max-nodes",
                                    "-W", "-H", "--threads", "--depth", "--normals", "--ids",
                                    "--aa-samples", "--aa-threshold", "--max-trace-level",
                                    "--max-channels", "--max-diff", "--min-psnr",
                                    "--max-silhouette"};
    for (size_t k = 0; k < sizeof v / sizeof v[0]; k++)
        if (!strcmp(a, v[k]))
            return true;
    return false;
}

static bool is_command(const char *a)
{
    return !strcmp(a, "render") || !strcmp(a, "pov") || !strcmp(a, "compare");
}

bool cli_render_wanted(int argc, char **argv)
{
    if (argc > 1 && is_command(argv[1]))
        return true;
    bool image = false;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (a[0] != '-' || !a[1]) {
            if (!strcmp(a, "check") || !strcmp(a, "dump"))
                return false;
            continue;
        }
        if (!strcmp(a, "-o") && i + 1 < argc)
            image = cli_ends_with(argv[i + 1], ".png") || cli_ends_with(argv[i + 1], ".ppm");
        if (takes_value(a))
            i++;
    }
    return image;
}

/* ---- option values ------------------------------------------------------------------------- */

/* A whole number in [lo, hi] as the value of opt. */
static bool parse_int(const char *opt, const char *s, long lo, long hi, int *out)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    if (errno || end == s || *end || v < lo || v > hi) {
        usage_error("%s needs a whole number from %ld to %ld, got '%s'", opt, lo, hi, s);
        return false;
    }
    *out = (int)v;
    return true;
}

/* n comma-separated finite numbers; returns how many were read, -1 on a malformed list. */
static int parse_list(const char *s, double *out, int max)
{
    int n = 0;
    while (*s) {
        char *end;
        errno = 0;
        double v = strtod(s, &end);
        if (end == s || errno || !isfinite(v) || n == max)
            return -1;
        out[n++] = v;
        s = end;
        if (*s == ',')
            s++;
        else if (*s)
            return -1;
    }
    return n;
}

static bool parse_imgsize(const char *s, Cmd *c)
{
    double v[2];
    if (parse_list(s, v, 2) != 2 || v[0] != (int)v[0] || v[1] != (int)v[1] || v[0] < 1 ||
        v[1] < 1 || v[0] > RENDER_MAX_SIDE || v[1] > RENDER_MAX_SIDE) {
        usage_error("--imgsize needs W,H: two whole numbers from 1 to %d, got '%s'",
                    RENDER_MAX_SIDE, s);
        return false;
    }
    c->ro.width = (int)v[0];
    c->ro.height = (int)v[1];
    return true;
}

static bool parse_camera(const char *s, Cmd *c)
{
    int n = parse_list(s, c->view.v, 7);
    if (n != 6 && n != 7) {
        usage_error("--camera needs 7 numbers (translate x,y,z, rotate x,y,z, distance) or 6 "
                    "(eye x,y,z, centre x,y,z), got '%s'", s);
        return false;
    }
    c->view.kind = n == 7 ? RENDER_VIEW_GIMBAL : RENDER_VIEW_VECTOR;
    return true;
}

static bool parse_aa(const char *s, Cmd *c)
{
    if (!strcmp(s, "off") || !strcmp(s, "none"))
        c->ro.aa = RENDER_AA_OFF;
    else if (!strcmp(s, "grid") || !strcmp(s, "on"))
        c->ro.aa = RENDER_AA_GRID;
    else if (!strcmp(s, "adaptive"))
        c->ro.aa = RENDER_AA_ADAPTIVE;
    else {
        usage_error("--aa is off, grid or adaptive, got '%s'", s);
        return false;
    }
    return true;
}

static bool parse_threshold(const char *s, Cmd *c)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || !(v >= 0) || !isfinite(v)) {
        usage_error("--aa-threshold needs a number >= 0, got '%s'", s);
        return false;
    }
    c->ro.aa_threshold = v;
    return true;
}

static bool parse_projection(const char *s, Cmd *c)
{
    if (!strcmp(s, "o") || !strcmp(s, "ortho") || !strcmp(s, "orthographic"))
        c->view.projection = 1;
    else if (!strcmp(s, "p") || !strcmp(s, "perspective"))
        c->view.projection = 0;
    else {
        usage_error("--projection is o (orthographic) or p (perspective), got '%s'", s);
        return false;
    }
    return true;
}

/* -D name=value: a name, '=', a value that is not blank (the evaluator reports the rest). */
static bool check_define(const char *d)
{
    const char *eq = strchr(d, '=');
    if (!eq || eq == d || !eq[1 + strspn(eq + 1, " \t")]) {
        usage_error("-D needs name=value, got '%s'", d);
        return false;
    }
    return true;
}

/* ---- the command line ------------------------------------------------------------------ */

/* If argv[*i] is option name with a value ("--name=V", "--name V", "-WV" for short ones),
 * returns the value (advancing *i past a separate one); NULL if it is another argument.
 * *missing is set when the value is absent. */
static const char *value_of(const char *name, int argc, char **argv, int *i, bool *missing)
{
    const char *a = argv[*i];
    size_t n = strlen(name);
    if (strncmp(a, name, n) != 0)
        return NULL;
    if (a[n] == '\0') {
        if (*i + 1 >= argc) {
            *missing = true;
            return NULL;
        }
        return argv[++*i];
    }
    if (a[n] == '=' && a[1] == '-')
        return a + n + 1;
    if (a[1] != '-' && n == 2)  /* -W64, -Dx=1 */
        return a + n;
    return NULL;
}

/* compare's thresholds: --max-channels, --max-silhouette, --max-diff, --min-psnr. */
static bool threshold(const char *name, const char *v, Cmd *c)
{
    if (!strcmp(name, "--max-channels"))
        return parse_int(name, v, 0, INT32_MAX, &c->cmp.max_channels);
    if (!strcmp(name, "--max-silhouette"))
        return parse_int(name, v, 0, INT32_MAX, &c->cmp.max_silhouette);
    if (!strcmp(name, "--max-diff"))
        return parse_int(name, v, 0, 255, &c->cmp.max_diff);
    char *end;
    double x = strtod(v, &end);
    if (end == v || *end || !(x >= 0)) {
        usage_error("--min-psnr needs a number of dB >= 0 (inf allowed), got '%s'", v);
        return false;
    }
    c->cmp.min_psnr = x;
    return true;
}

/* One option with a value; returns 1 if it was one (and handled), 0 if not, -1 on error. */
static int valued(const char *name, const char *v, Cmd *c)
{
    int n;
    if (!*v) {
        usage_error("%s needs a value", name);
        return -1;
    }
    if (!strcmp(name, "-o")) c->out = v;
    else if (!strcmp(name, "--depth")) c->depth = v;
    else if (!strcmp(name, "--normals")) c->normals = v;
    else if (!strcmp(name, "--ids")) c->ids = v;
    else if (!strcmp(name, "-D")) {
        if (!check_define(v))
            return -1;
        c->defines[c->ndef++] = v;
    } else if (!strcmp(name, "-W") || !strcmp(name, "-H")) {
        if (!parse_int(name, v, 1, RENDER_MAX_SIDE, &n))
            return -1;
        *(name[1] == 'W' ? &c->ro.width : &c->ro.height) = n;
    } else if (!strcmp(name, "--imgsize")) return parse_imgsize(v, c) ? 1 : -1;
    else if (!strcmp(name, "--camera")) return parse_camera(v, c) ? 1 : -1;
    else if (!strcmp(name, "--projection")) return parse_projection(v, c) ? 1 : -1;
    else if (!strcmp(name, "--aa")) return parse_aa(v, c) ? 1 : -1;
    else if (!strcmp(name, "--aa-threshold")) return parse_threshold(v, c) ? 1 : -1;
    else if (!strcmp(name, "--aa-samples"))
        return parse_int(name, v, 2, 16, &c->ro.aa_n) ? 1 : -1;
    else if (!strcmp(name, "--threads"))
        return parse_int(name, v, 0, MAX_THREADS, &c->ro.threads) ? 1 : -1;
    else if (!strcmp(name, "--max-trace-level"))
        return parse_int(name, v, 1, 256, &c->ro.max_trace_level) ? 1 : -1;
    else if (!strcmp(name, "--max-channels") || !strcmp(name, "--max-silhouette") ||
             !strcmp(name, "--max-diff") || !strcmp(name, "--min-psnr")) {
        c->cmp_given = true;
        return threshold(name, v, c) ? 1 : -1;
    } else if (!strcmp(name, "--max-memory")) {
        if (!parse_int(name, v, 1, 1 << 30, &n))
            return -1;
        c->mem_mib = (size_t)n;
    } else if (!strcmp(name, "--max-depth") || !strcmp(name, "--max-nodes")) {
        if (!parse_int(name, v, 1, 1 << 30, &n))
            return -1;
        *(!strcmp(name, "--max-depth") ? &c->max_depth : &c->max_nodes) = (size_t)n;
    } else
        return 0;
    return 1;
}

static bool flag(const char *a, Cmd *c)
{
    if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) c->quiet = true;
    else if (!strcmp(a, "--stats")) c->stats = true;
    else if (!strcmp(a, "--strict")) c->strict = true;
    else if (!strcmp(a, "--viewall")) c->view.viewall = 1;
    else if (!strcmp(a, "--autocenter")) c->view.autocenter = 1;
    else if (!strcmp(a, "-h") || !strcmp(a, "--help")) c->help = true;
    else return false;
    return true;
}

static int parse_args(int argc, char **argv, Cmd *c)
{
    static const char *const names[] = {
        "-o", "-D", "-W", "-H", "--imgsize", "--camera", "--projection", "--aa-samples",
        "--aa-threshold", "--aa", "--threads", "--max-trace-level", "--max-memory",
        "--max-depth", "--max-nodes", "--depth", "--normals", "--ids", "--max-channels",
        "--max-diff", "--min-psnr", "--max-silhouette"};
    c->mode = !strcmp(argv[0], "pov") ? MODE_POV : !strcmp(argv[0], "compare") ? MODE_COMPARE
                                                                               : MODE_RENDER;
    for (int i = is_command(argv[0]) ? 1 : 0; i < argc; i++) {
        const char *a = argv[i];
        int done = 0;
        for (size_t k = 0; !done && k < sizeof names / sizeof names[0]; k++) {
            bool missing = false;
            const char *v = value_of(names[k], argc, argv, &i, &missing);
            if (missing)
                return usage_error("option '%s' needs a value", names[k]);
            if (v && (done = valued(names[k], v, c)) < 0)
                return RENDER_EX_USAGE;
        }
        if (done || flag(a, c))
            continue;
        if (a[0] == '-' && a[1])
            return usage_error("unknown option '%s'", a);
        if (c->file)
            return usage_error("unexpected argument '%s' (give one FILE)", a);
        c->file = a;
    }
    if (c->help)
        return 0;
    if (!c->file)
        return usage_error("missing FILE");
    bool extra = c->depth || c->normals || c->ids || c->ro.aa != RENDER_AA_OFF;
    if (c->mode != MODE_RENDER && extra)
        return usage_error("--depth, --normals, --ids and --aa are options of 'qcsg render'");
    if (c->mode != MODE_COMPARE && c->cmp_given)
        return usage_error("--max-channels, --max-diff, --min-psnr and --max-silhouette are "
                           "options of 'qcsg compare'");
    if (c->mode == MODE_POV && c->out && strcmp(c->out, "-") && !cli_ends_with(c->out, ".pov"))
        return usage_error("the POV-Ray scene '%s' must end in .pov", c->out);
    if (c->mode == MODE_RENDER && !c->out)
        return usage_error("give -o OUT.png or -o OUT.ppm for '%s'", c->file);
    /* two images into one file: the second would replace the first */
    const char *outs[OUTPUTS], *flag[OUTPUTS] = {"-o", "--depth", "--normals", "--ids"};
    outputs_of(c, outs);
    for (int a = 0; a < OUTPUTS; a++)
        for (int b = a + 1; b < OUTPUTS; b++)
            if (outs[a] && outs[b] && same_file(outs[a], outs[b]))
                return usage_error("%s and %s name the same file '%s'", flag[a], flag[b],
                                   outs[a]);
    return 0;
}

/* ---- messages ---------------------------------------------------------------------------- */

static void on_lang_message(void *ctx, const LangMessage *m)
{
    const Cmd *c = ctx;
    cli_print_message(m, stdout, c->quiet);
}

/* "FILE:LINE:COL: level: text" for a message about a node of the script, as the language's
 * messages are placed; "WHERE: level: text" for one about the whole run. */
static void print_message(const Cmd *c, const char *level, CsgPlace pl, const char *text)
{
    if (pl.file)
        fprintf(stderr, "%s:%u:%u: %s: %s", pl.file, (unsigned)pl.line, (unsigned)pl.col, level,
                text);
    else
        fprintf(stderr, "%s: %s: %s", c->where, level, text);
}

static void on_render_message(void *ctx, RenderLevel level, CsgPlace where, const char *text)
{
    const Cmd *c = ctx;
    static const char *const names[] = {"note", "warning", "error"};
    if (level == RENDER_WARNING && c->strict)
        level = RENDER_ERROR;  /* counted as a warning still: strict_stop ends the run */
    print_message(c, names[level], where, text);
    fputc('\n', stderr);
}

/* ---- progress ------------------------------------------------------------------------------ */

typedef struct Bar {
    bool shown;
} Bar;

static void fmt_rate(double r, char *buf, size_t n)
{
    if (r >= 1e6)
        snprintf(buf, n, "%.1fM", r / 1e6);
    else if (r >= 1e3)
        snprintf(buf, n, "%.1fk", r / 1e3);
    else
        snprintf(buf, n, "%.0f", r);
}

/* "[=========>          ]  45%  12.3M rays/s  0:04 left", rewritten in place. */
static void on_progress(void *ctx, const RenderProgress *p)
{
    Bar *b = ctx;
    enum { WIDTH = 30 };
    double f = p->total ? (double)p->done / (double)p->total : 1.0;
    int fill = (int)(f * WIDTH);
    char bar[WIDTH + 1], rate[32];
    for (int i = 0; i < WIDTH; i++)
        bar[i] = i < fill ? '=' : i == fill ? '>' : ' ';
    bar[WIDTH] = '\0';
    fmt_rate(p->seconds > 0 ? (double)p->rays / p->seconds : 0.0, rate, sizeof rate);
    double left = f > 0 ? p->seconds * (1.0 - f) / f : 0.0;
    fprintf(stderr, "\r[%s] %3d%%  %s rays/s  %d:%02d left ", bar, (int)(f * 100), rate,
            (int)left / 60, (int)left % 60);
    fflush(stderr);
    b->shown = true;
}

static void bar_clear(Bar *b)
{
    if (b->shown)
        fputs("\r\033[K", stderr);
    b->shown = false;
}

/* ---- the pipeline ---------------------------------------------------------------------- */

static double seconds(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* Every output can be written, checked before the work starts. */
static int check_outputs(const Cmd *c, RenderDiag *d)
{
    if (c->mode != MODE_RENDER)
        return 0;  /* pov writes through render_pov_export; compare checks its folder */
    const char *outs[OUTPUTS];
    outputs_of(c, outs);
    for (int k = 0; k < OUTPUTS; k++) {
        if (!outs[k])
            continue;
        int rc = render_output_check(outs[k], d);
        if (rc)
            return rc;
    }
    return 0;
}

static int write_outputs(const Cmd *c, const RenderImage *img, RenderDiag *d)
{
    const char *outs[OUTPUTS];
    outputs_of(c, outs);
    RenderLayer layers[OUTPUTS] = {RENDER_LAYER_COLOR, RENDER_LAYER_DEPTH, RENDER_LAYER_NORMAL,
                                   RENDER_LAYER_ID};
    for (int k = 0; k < OUTPUTS; k++) {
        if (!outs[k])
            continue;
        int rc = render_image_write(img, layers[k], outs[k], d);
        if (rc)
            return rc;
    }
    return 0;
}

/* The script into a scene; libpath from OPENSCADPATH. */
static int run_script(Cmd *c, CsgMem *mem, CsgScene **scene)
{
    LangOptions opt = {0};
    opt.defines = c->defines;
    opt.ndefines = c->ndef;
    opt.strict = c->strict;
    opt.on_message = on_lang_message;
    opt.ctx = c;
    opt.max_memory = mem->limit;
    opt.max_depth = c->max_depth;
    opt.max_nodes = c->max_nodes;
    const char *libpath[MAX_LIB];
    size_t nlib = 0;
    const char *osp = getenv("OPENSCADPATH");
    char *copy = osp ? strdup(osp) : NULL;
    for (char *t = copy ? strtok(copy, ":") : NULL; t && nlib < MAX_LIB; t = strtok(NULL, ":"))
        libpath[nlib++] = t;
    opt.libpath = libpath;
    opt.nlibpath = nlib;
    int rc = lang_run(c->file, &opt, mem, scene);
    free(copy);
    return rc;
}

/* Renders a compiled scene and writes the outputs. */
/* Under --strict, a warning so far ends the run (exit 65) before anything is written. */
static int strict_stop(const Cmd *c, const RenderDiag *d)
{
    return c->strict && d->warnings ? LANG_EX_SCENE : 0;
}

static int render_scene(Cmd *c, const CsgScene *s, const CsgWorld *w, RenderDiag *d,
                        double parse_s, double build_s)
{
    RenderCamera cam;
    int rc = render_camera_resolve(s, w, &c->view, c->ro.width, c->ro.height, &cam, d);
    if (!rc)
        rc = strict_stop(c, d);
    if (rc)
        return rc;
    Bar bar = {false};
    if (!c->quiet && isatty(STDERR_FILENO)) {
        c->ro.progress = on_progress;
        c->ro.progress_ctx = &bar;
    }
    c->ro.depth = c->depth != NULL;
    c->ro.normals = c->normals != NULL;
    c->ro.ids = c->ids != NULL;
    RenderImage img;
    RenderStats st;
    rc = render_image(s, w, &cam, &c->ro, &img, &st, d);
    bar_clear(&bar);
    if (!rc && (rc = strict_stop(c, d)) != 0)
        render_image_fini(&img);
    if (rc)
        return rc;
    rc = write_outputs(c, &img, d);
    render_image_fini(&img);
    if (c->stats)
        render_stats_print(&st, parse_s, build_s, stderr);
    return rc;
}

/* qcsg pov: the camera resolved as for rendering, the scene exported. */
static int pov_scene(Cmd *c, const CsgScene *s, const CsgWorld *w, RenderDiag *d)
{
    RenderCamera cam;
    int rc = render_camera_resolve(s, w, &c->view, c->ro.width, c->ro.height, &cam, d);
    if (!rc)
        rc = strict_stop(c, d);
    if (rc)
        return rc;
    RenderPovOptions po;
    render_pov_options_init(&po);
    po.width = c->ro.width;
    po.height = c->ro.height;
    po.max_trace_level = c->ro.max_trace_level;
    po.source = c->file;
    po.world = w;
    rc = render_pov_export(s, &cam, &po, c->out ? c->out : "-", d);
    return rc ? rc : strict_stop(c, d);  /* the export's own warnings: written, but 65 */
}

static int compare_scene(Cmd *c, const CsgScene *s, const CsgWorld *w, RenderDiag *d)
{
    RenderCamera cam;
    int rc = render_camera_resolve(s, w, &c->view, c->ro.width, c->ro.height, &cam, d);
    if (!rc)
        rc = strict_stop(c, d);
    if (rc)
        return rc;
    c->cmp.dir = c->out;
    c->cmp.source = c->file;
    c->cmp.quiet = c->quiet;
    rc = cli_compare_scene(&c->cmp, s, w, &cam, &c->ro, d);
    return rc ? rc : strict_stop(c, d);
}

/* The world's warnings (open meshes drawn as surfaces, solids left out): true when --strict
 * makes them fatal. */
static bool mesh_warning(const Cmd *c, const CsgWorld *w)
{
    size_t n, i = 0;
    const CsgNode *at;
    for (const char *text; (text = csg_world_warning(w, i, &n, &at)); i++) {
        print_message(c, c->strict ? "error" : "warning", csg_node_place(c->scene, at), text);
        if (n > 1)
            fprintf(stderr, " (and %zu more such warnings)", n - 1);
        fputc('\n', stderr);
    }
    return i > 0 && c->strict;
}

static int pipeline(Cmd *c)
{
    RenderDiag d = {on_render_message, c, 0, 0};
    int rc = render_options_check(&c->ro, &d);
    if (!rc)
        rc = check_outputs(c, &d);
    if (rc)
        return rc;
    CsgMem mem = {0};
    mem.limit = c->mem_mib << 20;
    CsgScene *scene = NULL;
    double t0 = seconds();
    rc = run_script(c, &mem, &scene);
    double t1 = seconds();
    c->where = c->file;
    c->scene = scene;
    if (rc)
        return rc;
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    if (w)
        csg_world_pov_bounding(w, render_light_count(scene));  /* as POV-Ray's picture */
    double t2 = seconds();
    if (!w) {
        fprintf(stderr, "qcsg: error: out of memory building the scene\n");
        rc = LANG_EX_INTERNAL;
    } else if (err && c->mode != MODE_POV) {
        print_message(c, "error", csg_node_place(c->scene, csg_world_error_at(w)), err);
        fputc('\n', stderr);
        rc = LANG_EX_SCENE;
    } else if (mesh_warning(c, w)) {
        rc = LANG_EX_SCENE;  /* --strict */
    } else if (c->mode == MODE_POV) {
        rc = pov_scene(c, scene, err ? NULL : w, &d);  /* POV-Ray can draw what qcsg can't */
    } else if (c->mode == MODE_COMPARE) {
        rc = compare_scene(c, scene, w, &d);
    } else {
        rc = render_scene(c, scene, w, &d, t1 - t0, t2 - t1);
    }
    csg_world_free(w);
    csg_scene_free(scene);
    return rc;
}

int cli_render_main(int argc, char **argv)
{
    if (argc < 1)
        return usage_error("missing FILE");
    Cmd c;
    memset(&c, 0, sizeof c);
    render_options_init(&c.ro);
    c.ro.width = c.ro.height = 512;  /* OpenSCAD's default image */
    render_view_init(&c.view);
    c.where = "qcsg";
    cli_compare_init(&c.cmp);
    c.defines = calloc((size_t)argc + 1, sizeof *c.defines);
    if (!c.defines)
        return RENDER_EX_INTERNAL;
    int rc = parse_args(argc, argv, &c);
    if (!rc && c.help)
        fputs(c.mode == MODE_POV ? pov_usage : c.mode == MODE_COMPARE ? compare_usage : usage,
              stdout);
    else if (!rc)
        rc = pipeline(&c);
    free(c.defines);
    if (fflush(stdout) != 0 && rc == 0)
        rc = RENDER_EX_IO;
    return rc;
}
