/* compare_cmd.c - `qcsg compare SCENE`: the driver renders the scene with qcsg, exports it
 * (render/pov_export.c) and renders the SDL with `povray` from PATH at the same size without
 * anti-aliasing, then measures the two 8-bit images: differing channels, largest and mean
 * difference, PSNR, and the agreement of the silhouettes (qcsg's object ids against a second
 * POV-Ray render with flat white solids on black).  Writes both images, an amplified
 * difference and an HTML page to a folder; temporary files are removed on every path. */
#include "compare_cmd.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

enum { DIFF_GAIN = 32,      /* the difference image shows |a - b| * 32 */
       POV_LINES = 20 };    /* at most this many lines of POV-Ray's output are shown */

void cli_compare_init(CliCompare *c)
{
    memset(c, 0, sizeof *c);
}

/* ---- paths and temporary files ------------------------------------------------------------- */

typedef struct Job {
    const CliCompare *c;
    RenderDiag *d;
    char *dir;
    char *tmp[16];          /* temporary files to remove at the end */
    int ntmp;
    int width, height;
    const CsgWorld *world;  /* for the exporter's camera-inside warning */
    char *pov_warnings;     /* POV-Ray's warning lines, newline-separated (malloc) */
    size_t nwarn;
} Job;

static char *join(const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = malloc(n);
    if (p)
        snprintf(p, n, "%s/%s", dir, name);
    return p;
}

static int fail(Job *j, int code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int fail(Job *j, int code, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("qcsg: error: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    j->d->errors++;
    return code;
}

/* A new empty temporary file in the output folder, named .qcsg-WHAT-XXXXXX.EXT; its path is
 * kept for removal.  NULL on failure (reported). */
static char *temp_file(Job *j, const char *what, const char *ext)
{
    size_t n = strlen(j->dir) + strlen(what) + strlen(ext) + 20;
    char *p = malloc(n);
    if (!p || j->ntmp == (int)(sizeof j->tmp / sizeof j->tmp[0])) {
        free(p);
        fail(j, 70, "out of memory");
        return NULL;
    }
    snprintf(p, n, "%s/.qcsg-%s-XXXXXX%s", j->dir, what, ext);
    int fd = mkstemps(p, (int)strlen(ext));
    if (fd < 0) {
        fail(j, 74, "cannot write in '%s': %s", j->dir, strerror(errno));
        free(p);
        return NULL;
    }
    close(fd);
    j->tmp[j->ntmp++] = p;
    return p;
}

static void cleanup(Job *j)
{
    for (int i = 0; i < j->ntmp; i++) {
        remove(j->tmp[i]);
        free(j->tmp[i]);
    }
    j->ntmp = 0;
    free(j->pov_warnings);
    free(j->dir);
}

/* The output folder: made if missing (its parent must exist). */
static int make_dir(Job *j)
{
    const CliCompare *c = j->c;
    if (c->dir) {
        j->dir = strdup(c->dir);
    } else {
        const char *base = strrchr(c->source, '/');
        base = base ? base + 1 : c->source;
        size_t n = strlen(base);
        if (n > 5 && !strcmp(base + n - 5, ".scad"))
            n -= 5;
        j->dir = malloc(n + 9);
        if (j->dir)
            snprintf(j->dir, n + 9, "%.*s.compare", (int)n, base);
    }
    if (!j->dir)
        return fail(j, 70, "out of memory");
    /* povray is given the files' names in quotes, and has no escape for a quote itself */
    if (strchr(j->dir, '"'))
        return fail(j, 64, "povray cannot be given a path with a double quote in it: '%s'",
                    j->dir);
    struct stat st;
    if (mkdir(j->dir, 0777) != 0 && !(errno == EEXIST && stat(j->dir, &st) == 0 &&
                                       S_ISDIR(st.st_mode)))
        return fail(j, 74, "cannot create the folder '%s': %s", j->dir,
                    errno == EEXIST ? "a file is in the way" : strerror(errno));
    if (access(j->dir, W_OK) != 0)
        return fail(j, 74, "cannot write in '%s': %s", j->dir, strerror(errno));
    return 0;
}

/* ---- POV-Ray ------------------------------------------------------------------------------- */

static bool is_warning(const char *line)
{
    return strstr(line, "Warning:") || strstr(line, "Possible Parse Error");
}

/* POV-Ray's message when it gave up waiting for its own threads, and how often to try. */
#define POV_THREAD_TIMEOUT "Timed out waiting for worker thread startup"
enum { POV_ATTEMPTS = 3 };

/* Does POV-Ray's log hold text? */
static bool log_has(const char *log, const char *text)
{
    FILE *f = fopen(log, "r");
    if (!f)
        return false;
    char line[1024];
    bool found = false;
    while (!found && fgets(line, sizeof line, f))
        found = strstr(line, text) != NULL;
    fclose(f);
    return found;
}

/* Reads POV-Ray's log: keeps its warning lines; on failure shows the error part. */
static void read_log(Job *j, const char *log, bool failed)
{
    FILE *f = fopen(log, "r");
    if (!f)
        return;
    char line[1024];
    char *lines[POV_LINES];
    int nl = 0, first_err = -1, shown = 0;
    size_t wlen = 0;
    while (fgets(line, sizeof line, f)) {
        char *cr = strrchr(line, '\r');   /* progress lines rewrite themselves with \r */
        char *text = cr ? cr + 1 : line;
        text[strcspn(text, "\n")] = '\0';
        if (is_warning(text)) {
            size_t n = strlen(text);
            char *w = realloc(j->pov_warnings, wlen + n + 2);
            if (w) {
                memcpy(w + wlen, text, n);
                w[wlen + n] = '\n';
                w[wlen + n + 1] = '\0';
                wlen += n + 1;
                j->pov_warnings = w;
                j->nwarn++;
            }
            if (!j->c->quiet || failed)
                fprintf(stderr, "povray: %s\n", text);
        }
        if (!failed)
            continue;
        if (first_err < 0 && (strstr(text, "Error") || strstr(text, "error")))
            first_err = 0;
        if (first_err >= 0 && !is_warning(text) && shown < POV_LINES) {
            fprintf(stderr, "povray: %s\n", text);
            shown++;
        }
        if (first_err < 0 && *text) {  /* the tail, in case no line names an error */
            if (nl == POV_LINES) {
                free(lines[0]);
                memmove(lines, lines + 1, (POV_LINES - 1) * sizeof *lines);
                nl--;
            }
            lines[nl] = strdup(text);
            if (lines[nl])
                nl++;
        }
    }
    fclose(f);
    for (int i = 0; i < nl; i++) {
        if (first_err < 0)
            fprintf(stderr, "povray: %s\n", lines[i]);
        free(lines[i]);
    }
}

/* A signal that ends compare (SIGINT, SIGTERM, SIGHUP) first stops POV-Ray and removes the
 * job's temporary files, so none is left in the folder.  A handler reaches them only through
 * these, set for the job's run and cleared after: the one mutable state of the file. */
static Job *volatile signal_job;
static volatile pid_t signal_child;
static const int ending_signals[] = {SIGINT, SIGTERM, SIGHUP};

static void on_ending_signal(int sig)
{
    if (signal_child > 0)
        kill(signal_child, SIGTERM);
    Job *j = signal_job;
    for (int i = 0; j && i < j->ntmp; i++)
        unlink(j->tmp[i]);
    signal(sig, SIG_DFL);
    raise(sig);
}

/* Installs on_ending_signal for job j (saving the old actions in old), or with j NULL puts
 * the old actions back. */
static void guard_signals(Job *j, struct sigaction old[3])
{
    for (int i = 0; i < 3; i++) {
        if (!j) {
            sigaction(ending_signals[i], &old[i], NULL);
            continue;
        }
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_ending_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(ending_signals[i], &sa, &old[i]);
    }
    signal_job = j;
}

/* Runs povray on pov, writing png; its output goes to a log.  0, or an exit status. */
static int run_povray(Job *j, const char *pov, const char *png)
{
    char *log = temp_file(j, "povray", ".log");
    if (!log)
        return 74;
    char w[32], h[32], in[4096], out[4096];
    snprintf(w, sizeof w, "+W%d", j->width);
    snprintf(h, sizeof h, "+H%d", j->height);
    /* quoted: POV-Ray splits an option's file name at a space otherwise (make_dir has
     * refused a folder with a quote in its name) */
    if (snprintf(in, sizeof in, "+I\"%s\"", pov) >= (int)sizeof in ||
        snprintf(out, sizeof out, "+O\"%s\"", png) >= (int)sizeof out)
        return fail(j, 64, "the path is too long for povray: '%s'", j->dir);
    char a0[] = "povray", a1[] = "-D", a2[] = "-GR", a3[] = "-GS", a4[] = "+FN", a7[] = "-A";
    char *argv[] = {a0, a1, a2, a3, a4, w, h, a7, in, out, NULL};
    char cmd[8400];
    snprintf(cmd, sizeof cmd, "povray -D -GR -GS +FN %s %s -A %s %s", w, h, in, out);
    int status;
    for (int attempt = 1;; attempt++) {
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&fa, 2, log, O_WRONLY | O_TRUNC, 0);
        pid_t pid;
        int e = posix_spawnp(&pid, "povray", &fa, NULL, argv, environ);
        posix_spawn_file_actions_destroy(&fa);
        signal_child = e == 0 ? pid : 0;
        if (e != 0)
            return fail(j, 70, "cannot run '%s': %s (install POV-Ray 3.7: apt-get install "
                        "povray)", cmd, e == ENOENT ? "povray is not in PATH" : strerror(e));
        while (waitpid(pid, &status, 0) < 0)
            if (errno != EINTR) {
                signal_child = 0;
                return fail(j, 70, "waiting for povray: %s", strerror(errno));
            }
        signal_child = 0;
        /* POV-Ray 3.7 gives up when its render threads are slow to start, as on a loaded
         * machine ("Timed out waiting for worker thread startup"); that run says nothing
         * about the scene, so it is run again, up to three times in all */
        bool failed = !WIFEXITED(status) || WEXITSTATUS(status) != 0;
        if (!failed || attempt == POV_ATTEMPTS || !log_has(log, POV_THREAD_TIMEOUT))
            break;
    }
    bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    read_log(j, log, !ok);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
        return fail(j, 70, "cannot run '%s': povray could not be started", cmd);
    if (!ok && WIFEXITED(status))
        return fail(j, 70, "povray failed (exit status %d): %s", WEXITSTATUS(status), cmd);
    if (!ok)
        return fail(j, 70, "povray was killed by signal %d: %s", WTERMSIG(status), cmd);
    return 0;
}

/* POV-Ray's image of the exported scene (mask: the silhouette variant) into *px. */
static int pov_image(Job *j, const CsgScene *s, const RenderCamera *cam, int trace_level,
                     bool mask, unsigned char **px)
{
    /* the scene stays in the folder; the mask is temporary (temp_file keeps its path) */
    char *pov = mask ? temp_file(j, "mask", ".pov") : join(j->dir, "scene.pov");
    char *png = temp_file(j, mask ? "mask" : "povray", ".png");
    if (!pov || !png) {
        if (!mask)
            free(pov);
        return pov ? 74 : fail(j, 70, "out of memory");
    }
    RenderPovOptions po;
    render_pov_options_init(&po);
    po.width = j->width;
    po.height = j->height;
    po.max_trace_level = trace_level;
    po.mask = mask;
    po.source = j->c->source;
    po.world = j->world;
    int rc = render_pov_export(s, cam, &po, pov, mask ? NULL : j->d);
    if (!rc)
        rc = run_povray(j, pov, png);
    int w = 0, h = 0;
    if (!rc && (rc = render_png_read(png, px, &w, &h, j->d)) == 0 &&
        (w != j->width || h != j->height))
        rc = fail(j, 70, "povray wrote a %dx%d image for %dx%d", w, h, j->width, j->height);
    if (!mask) {
        char *final = join(j->dir, "povray.png");
        if (!rc && (!final || rename(png, final) != 0))
            rc = fail(j, 74, "cannot write '%s': %s", final ? final : "povray.png",
                      strerror(errno));
        free(final);
        free(pov);
    }
    return rc;
}

/* ---- measures ------------------------------------------------------------------------------ */

typedef struct Measures {
    long channels, pixels;       /* differing channels, and pixels with one */
    int max_diff;
    double mean_diff, psnr;      /* mean over all channels; PSNR in dB (inf: identical) */
    long silhouette;             /* pixels whose masks disagree */
    long q_obj, p_obj;           /* pixels on an object, per renderer */
} Measures;

static void measure(const unsigned char *a, const unsigned char *b, const uint32_t *ids,
                    const unsigned char *mask, size_t n, Measures *m, unsigned char *diff)
{
    memset(m, 0, sizeof *m);
    double sum = 0, sq = 0;
    for (size_t i = 0; i < n; i++) {
        bool any = false;
        for (int k = 0; k < 3; k++) {
            int dv = abs((int)a[3 * i + k] - (int)b[3 * i + k]);
            sum += dv;
            sq += (double)dv * dv;
            if (dv) {
                m->channels++;
                any = true;
            }
            if (dv > m->max_diff)
                m->max_diff = dv;
            diff[3 * i + k] = (unsigned char)(dv * DIFF_GAIN > 255 ? 255 : dv * DIFF_GAIN);
        }
        m->pixels += any;
        bool q = ids[i] != 0, p = mask[3 * i] > 127;
        m->q_obj += q;
        m->p_obj += p;
        m->silhouette += q != p;
    }
    m->mean_diff = sum / (3.0 * (double)n);
    double mse = sq / (3.0 * (double)n);
    m->psnr = mse > 0 ? 10.0 * log10(255.0 * 255.0 / mse) : (double)INFINITY;
}

static bool within(const CliCompare *c, const Measures *m, size_t nwarn)
{
    return m->channels <= c->max_channels && m->max_diff <= c->max_diff &&
           !(m->psnr < c->min_psnr) && m->silhouette <= c->max_silhouette && nwarn == 0;
}

/* ---- the report ---------------------------------------------------------------------------- */

static const char b64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/* The file at path as a data: URI into f. */
static int put_data_uri(FILE *f, const char *path)
{
    FILE *in = fopen(path, "rb");
    if (!in)
        return -1;
    fputs("data:image/png;base64,", f);
    unsigned char buf[3];
    size_t n;
    while ((n = fread(buf, 1, 3, in)) > 0) {
        unsigned v = (unsigned)buf[0] << 16 | (n > 1 ? (unsigned)buf[1] << 8 : 0) |
                     (n > 2 ? buf[2] : 0);
        char o[4] = {b64[v >> 18 & 63], b64[v >> 12 & 63], n > 1 ? b64[v >> 6 & 63] : '=',
                     n > 2 ? b64[v & 63] : '='};
        fwrite(o, 1, 4, f);
    }
    int rc = ferror(in) ? -1 : 0;
    fclose(in);
    return rc;
}

static void html_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else if (*s == '&') fputs("&amp;", f);
        else fputc(*s, f);
    }
}

static void fmt_psnr(double p, char *buf, size_t n)
{
    if (isinf(p))
        snprintf(buf, n, "inf");
    else
        snprintf(buf, n, "%.2f", p);
}

static int put_html(FILE *f, const Job *j, const Measures *m, bool ok)
{
    const CliCompare *c = j->c;
    long n = (long)j->width * j->height;
    char psnr[32];
    fmt_psnr(m->psnr, psnr, sizeof psnr);
    fputs("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>qcsg compare: ", f);
    html_text(f, c->source);
    fputs("</title>\n<style>body{font-family:sans-serif;margin:1.5em;background:#fafafa}"
          ".row{display:flex;flex-wrap:nowrap}figure{margin:0 1em 1em 0}"
          "img{width:320px;image-rendering:pixelated;border:1px solid #888}"
          "td,th{padding:2px 10px;text-align:left}.ok{color:#070}.bad{color:#b00}"
          "</style></head><body>\n<h2>", f);
    html_text(f, c->source);
    fprintf(f, " &mdash; %dx%d, anti-aliasing off</h2>\n", j->width, j->height);
    fprintf(f, "<p class=\"%s\"><b>%s</b></p>\n", ok ? "ok" : "bad",
            ok ? "within the thresholds" : "outside the thresholds");
    const char *names[] = {"qcsg.png", "povray.png", "diff.png"};
    const char *caps[] = {"qcsg", "POV-Ray 3.7", "difference &times;32"};
    fputs("<div class=\"row\">\n", f);
    for (int k = 0; k < 3; k++) {
        char *p = join(j->dir, names[k]);
        fputs("<figure><img alt=\"", f);
        fputs(names[k], f);
        fputs("\" src=\"", f);
        int rc = p ? put_data_uri(f, p) : -1;
        free(p);
        if (rc)
            return -1;
        fprintf(f, "\"><figcaption>%s</figcaption></figure>\n", caps[k]);
    }
    fputs("</div>\n", f);
    fputs("<table>\n<tr><th>measure</th><th>value</th><th>threshold</th></tr>\n", f);
    fprintf(f, "<tr><td>differing channels</td><td>%ld of %ld (%ld pixels)</td>"
            "<td>&le; %d</td></tr>\n", m->channels, 3 * n, m->pixels, c->max_channels);
    fprintf(f, "<tr><td>largest difference</td><td>%d</td><td>&le; %d</td></tr>\n",
            m->max_diff, c->max_diff);
    fprintf(f, "<tr><td>mean difference</td><td>%.6f</td><td></td></tr>\n", m->mean_diff);
    fprintf(f, "<tr><td>PSNR</td><td>%s dB</td><td>", psnr);
    if (c->min_psnr > 0)
        fprintf(f, "&ge; %g dB", c->min_psnr);
    fputs("</td></tr>\n", f);
    fprintf(f, "<tr><td>silhouettes disagree</td><td>%ld pixels (qcsg %ld, POV-Ray %ld on "
            "objects; agreement %.4f%%)</td><td>&le; %d</td></tr>\n", m->silhouette,
            m->q_obj, m->p_obj, 100.0 * (double)(n - m->silhouette) / (double)n,
            c->max_silhouette);
    fprintf(f, "<tr><td>POV-Ray warnings</td><td>%zu</td><td>0</td></tr>\n</table>\n",
            j->nwarn);
    if (j->pov_warnings) {
        fputs("<pre>", f);
        html_text(f, j->pov_warnings);
        fputs("</pre>\n", f);
    }
    fprintf(f, "<p>POV-Ray: <code>povray -D -GR -GS +FN +W%d +H%d -A +Iscene.pov "
            "+Opovray.png</code></p>\n</body></html>\n", j->width, j->height);
    return ferror(f) ? -1 : 0;
}

/* index.html through a temporary file renamed into place. */
static int write_html(Job *j, const Measures *m, bool ok)
{
    char *tmp = temp_file(j, "index", ".html");
    if (!tmp)
        return 74;
    FILE *f = fopen(tmp, "w");
    int rc = f ? put_html(f, j, m, ok) : -1;
    if (f && fclose(f) != 0)
        rc = -1;
    char *final = join(j->dir, "index.html");
    if (rc == 0 && (!final || chmod(tmp, 0644) != 0 || rename(tmp, final) != 0))
        rc = -1;
    int e = errno;
    free(final);
    if (rc)
        return fail(j, 74, "cannot write '%s/index.html': %s", j->dir, strerror(e ? e : EIO));
    return 0;
}

static void summary(const Job *j, const Measures *m, bool ok)
{
    char psnr[32];
    fmt_psnr(m->psnr, psnr, sizeof psnr);
    long n = (long)j->width * j->height;
    printf("%s (%dx%d): %ld of %ld channels differ (%ld pixels), max %d, mean %.6f, "
           "PSNR %s dB; silhouettes disagree on %ld pixels; %zu POV-Ray warnings: %s\n",
           j->c->source, j->width, j->height, m->channels, 3 * n, m->pixels, m->max_diff,
           m->mean_diff, psnr, m->silhouette, j->nwarn,
           ok ? "ok" : "OUTSIDE THE THRESHOLDS");
    printf("  report: %s/index.html\n", j->dir);
}

/* ---- the command --------------------------------------------------------------------------- */

/* qcsg's image: its 8-bit colours (as written to qcsg.png) and object ids. */
static int qcsg_image(Job *j, const CsgScene *s, const CsgWorld *w, const RenderCamera *cam,
                      RenderOptions *ro, RenderImage *img, unsigned char **px)
{
    ro->aa = RENDER_AA_OFF;
    ro->ids = true;
    ro->depth = ro->normals = false;
    int rc = render_image(s, w, cam, ro, img, NULL, j->d);
    if (rc)
        return rc;
    size_t n = (size_t)img->width * (size_t)img->height;
    *px = malloc(3 * n);
    if (!*px)
        return fail(j, 70, "out of memory");
    for (size_t i = 0; i < 3 * n; i++)
        (*px)[i] = render_encode_srgb((double)img->rgb[i]);
    char *p = join(j->dir, "qcsg.png");
    rc = p ? render_image_write(img, RENDER_LAYER_COLOR, p, j->d) : fail(j, 70, "out of memory");
    free(p);
    return rc;
}

static int compare(Job *j, const CsgScene *s, const CsgWorld *w, const RenderCamera *cam,
                   RenderOptions *ro)
{
    RenderImage img;
    memset(&img, 0, sizeof img);
    unsigned char *qpx = NULL, *ppx = NULL, *mpx = NULL, *dpx = NULL;
    int rc = qcsg_image(j, s, w, cam, ro, &img, &qpx);
    if (!rc)
        rc = pov_image(j, s, cam, ro->max_trace_level, false, &ppx);
    size_t n = (size_t)j->width * (size_t)j->height;
    /* the silhouettes: with no solid, no pixel (POV-Ray would warn of a mask file with no
     * object, lights being left out of it) */
    CsgBox b = csg_world_bounds(w);
    bool none = !(b.lo[0] <= b.hi[0] && b.lo[1] <= b.hi[1] && b.lo[2] <= b.hi[2]);
    if (!rc && none && !(mpx = calloc(3 * n, 1)))
        rc = fail(j, 70, "out of memory");
    if (!rc && !none)
        rc = pov_image(j, s, cam, ro->max_trace_level, true, &mpx);
    Measures m;
    if (!rc && !(dpx = malloc(3 * n)))
        rc = fail(j, 70, "out of memory");
    bool ok = false;
    if (!rc) {
        measure(qpx, ppx, img.id, mpx, n, &m, dpx);
        ok = within(j->c, &m, j->nwarn);
        char *p = join(j->dir, "diff.png");
        rc = p ? render_png_write_rgb8(p, dpx, j->width, j->height, j->d) : 70;
        free(p);
    }
    if (!rc)
        rc = write_html(j, &m, ok);
    if (!rc)
        summary(j, &m, ok);
    free(qpx);
    free(ppx);
    free(mpx);
    free(dpx);
    render_image_fini(&img);
    return rc ? rc : ok ? 0 : 1;
}

int cli_compare_scene(const CliCompare *c, const CsgScene *s, const CsgWorld *w,
                      const RenderCamera *cam, RenderOptions *ro, RenderDiag *d)
{
    Job j;
    memset(&j, 0, sizeof j);
    j.c = c;
    j.d = d;
    j.width = ro->width;
    j.world = w;
    j.height = ro->height;
    struct sigaction old[3];
    guard_signals(&j, old);
    int rc = make_dir(&j);
    if (!rc)
        rc = compare(&j, s, w, cam, ro);
    guard_signals(NULL, old);
    cleanup(&j);
    return rc;
}
