/* main.c - the qcsg command line: the only code that ties lang/, csg/ and render/ together.
 * Parses options, runs the language, prints diagnostics to stderr in the compiler's format
 * (and ECHO lines to stdout, or to stderr when the tree goes there), and writes outputs
 * atomically. */
#include "csg.h"
#include "lang.h"
#include "cli.h"
#include "render_cmd.h"

#include <errno.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define QCSG_VERSION "0.1.0"

static const char usage[] =
    "usage: qcsg COMMAND [options] FILE\n"
    "       qcsg FILE -o OUT.echo|OUT.csg|OUT.png|OUT.ppm [options]\n"
    "\n"
    "commands:\n"
    "  check FILE       parse and evaluate; print ECHO lines, warnings and errors\n"
    "  dump FILE        print the evaluated tree in OpenSCAD's .csg format\n"
    "  render FILE      ray-trace the scene to an image (see 'qcsg render --help')\n"
    "  pov FILE         write the scene as POV-Ray 3.7 SDL (see 'qcsg pov --help')\n"
    "  compare FILE     render with qcsg and POV-Ray, measure the difference\n"
    "\n"
    "options:\n"
    "  -o FILE          write the output there (.echo: OpenSCAD's echo log; .csg: the tree)\n"
    "  -D name=value    define a variable, as OpenSCAD's -D (repeatable)\n"
    "  --strict         treat warnings as errors\n"
    "  -q, --quiet      print no ECHO lines\n"
    "  --max-memory MIB limit the evaluator's memory (default 8192)\n"
    "  --max-depth N    limit nested calls (default 100000)\n"
    "  --max-nodes N    limit the scene's solids (default 50000000)\n"
    "  -h, --help       show this help\n"
    "  --version        show the version\n"
    "\n"
    "FILE may be '-' for standard input.  Library folders: OPENSCADPATH (':'-separated).\n";

typedef struct Out {
    bool quiet;
    bool echo_to_stderr; /* the tree goes to stdout: ECHO lines must not mix into it */
    bool color;
    char *log;          /* OpenSCAD-format echo log being collected */
    size_t loglen, logcap;
    bool keep_log;
    bool log_lost;      /* the log passed its memory limit: it must not be written */
    CsgMem logmem;
    const char *main_dir;  /* messages in the log name files relative to it */
} Out;

static void log_add(Out *o, const char *s, size_t n)
{
    if (!o->keep_log || o->log_lost)
        return;
    if (o->loglen + n + 1 > o->logcap) {
        size_t ncap = o->logcap ? o->logcap * 2 : 4096;
        while (ncap < o->loglen + n + 1)
            ncap *= 2;
        char *p = csg_mem_realloc(&o->logmem, o->log, o->logcap, ncap);
        if (!p) {
            o->log_lost = true;  /* a log missing lines is worse than none */
            return;
        }
        o->log = p;
        o->logcap = ncap;
    }
    memcpy(o->log + o->loglen, s, n);
    o->loglen += n;
}

static const char *rel(const Out *o, const char *path)
{
    size_t n = strlen(o->main_dir);
    if (n && strncmp(path, o->main_dir, n) == 0 && path[n] == '/')
        return path + n + 1;
    return path;
}

/* OpenSCAD's own line for a message: "WARNING: text in file F, line N". */
static void log_message(Out *o, const LangMessage *m)
{
    static const char *const prefix[] = {"ECHO: ", "WARNING: ", "DEPRECATED: ", "ERROR: ",
                                         NULL, "TRACE: "};
    if (!o->keep_log || !prefix[m->level])
        return;
    char line[2048];
    int n;
    /* the place goes after the message's own lines: the first, and continuation lines that
       start with a tab; other lines (a "Please see" hint) follow it */
    const char *nl = strchr(m->text, '\n');
    while (nl && nl[1] == '\t')
        nl = strchr(nl + 1, '\n');
    int head = nl ? (int)(nl - m->text) : (int)strlen(m->text);
    if (m->level == LANG_ECHO || !m->path || m->log_unplaced)
        n = snprintf(line, sizeof line, "%s%s\n", prefix[m->level], m->text);
    else
        n = snprintf(line, sizeof line, "%s%.*s in file %s, line %d%s\n", prefix[m->level],
                     head, m->text, rel(o, m->path), m->line, nl ? nl : "");
    if (n > 0)
        log_add(o, line, (size_t)n < sizeof line ? (size_t)n : sizeof line - 1);
}

static void on_message(void *ctx, const LangMessage *m)
{
    Out *o = ctx;
    log_message(o, m);
    cli_print_message(m, o->echo_to_stderr ? stderr : stdout, o->quiet);
}

/* Writes data to path through a temporary file in the same folder, flushed to disk and then
 * renamed into place: a reader sees the old file or the whole new one, never a part.  On
 * failure the temporary is removed, the old file stays, and the error is reported.
 * "-" writes to standard output. */
static int write_atomic(const char *path, int (*fn)(FILE *, void *), void *arg)
{
    if (strcmp(path, "-") == 0) {
        if (fn(stdout, arg) == 0 && fflush(stdout) == 0)
            return 0;
        fprintf(stderr, "qcsg: error: cannot write to standard output: %s\n",
                strerror(errno ? errno : EIO));
        return -1;
    }
    size_t n = strlen(path) + 32;
    char *tmp = malloc(n);
    if (!tmp) {
        fprintf(stderr, "qcsg: error: cannot write '%s': out of memory\n", path);
        return -1;
    }
    snprintf(tmp, n, "%s.tmp%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "wb");
    if (!f) {
        fprintf(stderr, "qcsg: error: cannot write '%s': %s\n", path, strerror(errno));
        free(tmp);
        return -1;
    }
    errno = 0;
    int rc = fn(f, arg);
    if (rc == 0 && (fflush(f) != 0 || fsync(fileno(f)) != 0))
        rc = -1;
    int err = errno;
    if (fclose(f) != 0 && rc == 0) {
        rc = -1;
        err = errno;
    }
    if (rc == 0 && rename(tmp, path) != 0) {
        rc = -1;
        err = errno;
    }
    if (rc != 0) {
        fprintf(stderr, "qcsg: error: cannot write '%s': %s\n", path,
                strerror(err ? err : EIO));
        remove(tmp);
    }
    free(tmp);
    return rc;
}

static int put_log(FILE *f, void *arg)
{
    Out *o = arg;
    if (o->loglen && fwrite(o->log, 1, o->loglen, f) != o->loglen)
        return -1;
    return ferror(f) ? -1 : 0;
}

static int put_csg(FILE *f, void *arg)
{
    return lang_scene_dump(arg, f);
}

static int usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int usage_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    cli_vusage_error("qcsg --help", fmt, ap);
    va_end(ap);
    return LANG_EX_USAGE;
}

/* A positive whole number no larger than max, as the value of option opt. */
static bool parse_count(const char *opt, const char *s, size_t max, size_t *out)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    bool ok = !errno && end != s && !*end && v > 0 && s[0] >= '0' && s[0] <= '9' && v <= max;
    if (!ok) {
        if (!errno && end != s && !*end && s[0] != '-' && v > max)
            usage_error("%s takes at most %zu, got '%s'", opt, max, s);
        else
            usage_error("%s needs a positive whole number, got '%s'", opt, s);
        return false;
    }
    *out = (size_t)v;
    return true;
}

/* -D name=value, as run.c reads it: a name (letters, digits, '_', a leading '$'), optional
 * blanks, '=', then a value that is not blank. */
static bool check_define(const char *d)
{
    const char *eq = strchr(d, '=');
    size_t n = eq ? (size_t)(eq - d) : 0;
    while (n && (d[n - 1] == ' ' || d[n - 1] == '\t'))
        n--;
    bool ok = n > 0;
    for (size_t k = 0; ok && k < n; k++) {
        char c = d[k];
        ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
             c == '_' || (c == '$' && k == 0 && n > 1);
    }
    if (!eq) {
        usage_error("-D needs name=value, got '%s' (no '=')", d);
        return false;
    }
    if (n == 0) {
        usage_error("-D needs name=value, got '%s' (no name before '=')", d);
        return false;
    }
    if (!ok) {
        usage_error("-D needs name=value, got '%s' ('%.*s' is not a variable name)", d,
                    (int)(eq - d), d);
        return false;
    }
    if (!eq[1 + strspn(eq + 1, " \t")]) {
        usage_error("-D needs name=value, got '%s' (the value is empty)", d);
        return false;
    }
    return true;
}

/* Options that take a value, as "-o V", "-oV" is not accepted, "--max-memory=V" is. */
static const char *const valued[] = {"-o", "-D", "--max-memory", "--max-depth", "--max-nodes"};

/* If a is an option that takes a value, returns its name and sets *v to the value (from
 * "--opt=V", "-DV" or the next argument, advancing *i); NULL if a is not such an option. */
static const char *valued_option(int argc, char **argv, int *i, const char **v, bool *missing)
{
    const char *a = argv[*i];
    *missing = false;
    for (size_t k = 0; k < sizeof valued / sizeof valued[0]; k++) {
        size_t n = strlen(valued[k]);
        if (strncmp(a, valued[k], n) != 0)
            continue;
        if (a[n] == '\0') {
            if (*i + 1 >= argc) {
                *missing = true;
                return valued[k];
            }
            *v = argv[++*i];
            return valued[k];
        }
        if (a[n] == '=' && a[1] == '-') {
            *v = a + n + 1;
            return valued[k];
        }
        if (k == 1) {  /* -Dname=value */
            *v = a + 2;
            return valued[k];
        }
    }
    return NULL;
}

/* Collects the arguments into opt/out and the out-parameters; returns 0, or an exit status
 * (usage errors, --help, --version). */
typedef struct Args {
    const char *cmd, *file, *outpath;
    const char **defines;
    size_t ndef, mem_mib;
} Args;

static int parse_args(int argc, char **argv, Args *g, LangOptions *opt, Out *out)
{
    const char *first = NULL;  /* the first plain argument, when it is not a command */
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = NULL;
        bool missing;
        const char *name = valued_option(argc, argv, &i, &v, &missing);
        if (missing)
            return usage_error("option '%s' needs a value", name);
        if (name) {
            size_t n = 0;
            if (!strcmp(name, "-o")) {
                if (!*v)
                    return usage_error("-o needs a file name");
                g->outpath = v;
            } else if (!strcmp(name, "-D")) {
                if (!check_define(v))
                    return LANG_EX_USAGE;
                g->defines[g->ndef++] = v;
            } else if (!strcmp(name, "--max-memory")) {
                if (!parse_count(name, v, SIZE_MAX >> 20, &n))
                    return LANG_EX_USAGE;
                g->mem_mib = n;
            } else if (!parse_count(name, v, (size_t)1 << 30, &n)) {
                return LANG_EX_USAGE;
            } else if (!strcmp(name, "--max-depth")) {
                opt->max_depth = n;
            } else {
                opt->max_nodes = n;
            }
        } else if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            return -1;
        } else if (!strcmp(a, "--version")) {
            printf("qcsg %s (OpenSCAD 2021.01 language, POV-Ray 3.7 shading)\n", QCSG_VERSION);
            return -1;
        } else if (!strcmp(a, "--strict")) {
            opt->strict = true;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            out->quiet = true;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (!g->cmd && !g->file && (!strcmp(a, "check") || !strcmp(a, "dump"))) {
            g->cmd = a;
        } else if (!g->file) {
            g->file = a;
            if (!g->cmd)
                first = a;
        } else if (first && !g->outpath) {
            return usage_error("unknown command '%s' (the commands are check, dump, render, pov and compare)", first);
        } else {
            return usage_error("unexpected argument '%s' (give one FILE)", a);
        }
    }
    if (!g->file)
        return usage_error("%s", g->cmd ? "missing FILE" : "missing COMMAND or FILE");
    if (!g->cmd && !g->outpath)
        return usage_error("give a command (check, dump) or -o OUT.echo|OUT.csg for '%s'",
                           g->file);
    const char *o = g->outpath;
    bool dump = g->cmd && !strcmp(g->cmd, "dump");
    /* .png and .ppm never get here: they go to the render command */
    if (o && !dump && !cli_ends_with(o, ".echo") && !cli_ends_with(o, ".csg"))
        return usage_error("cannot tell the output format of '%s' (use .echo, .csg, .png or "
                           ".ppm)", o);
    return 0;
}

/* Reports a failed write to standard output (a full disk, a closed pipe). */
static int check_stdout(int rc)
{
    if (fflush(stdout) == 0 && !ferror(stdout))
        return rc;
    fprintf(stderr, "qcsg: error: cannot write to standard output: %s\n",
            strerror(errno ? errno : EIO));
    return rc == LANG_OK ? LANG_EX_IO : rc;
}

static int qcsg_main(int argc, char **argv)
{
    if (cli_render_wanted(argc, argv))  /* qcsg render|pov|compare ..., qcsg FILE -o OUT.png */
        return cli_render_main(argc - 1, argv + 1);
    Args g = {0};
    g.defines = calloc((size_t)argc + 1, sizeof *g.defines);
    const char **libpath = calloc(256, sizeof *libpath);
    if (!g.defines || !libpath)
        return LANG_EX_INTERNAL;
    LangOptions opt = {0};
    Out out = {0};
    int prc = parse_args(argc, argv, &g, &opt, &out);
    if (prc != 0) {
        free(g.defines);
        free(libpath);
        return prc < 0 ? check_stdout(LANG_OK) : prc;
    }
    const char *file = g.file, *outpath = g.outpath;
    bool dump = (g.cmd && !strcmp(g.cmd, "dump")) ||
                (outpath && cli_ends_with(outpath, ".csg"));
    out.keep_log = outpath && cli_ends_with(outpath, ".echo") && !(g.cmd && !strcmp(g.cmd, "dump"));
    if (out.keep_log)
        out.quiet = true;
    out.echo_to_stderr = dump && (!outpath || !strcmp(outpath, "-"));
    /* the main file's folder: messages in the echo log name files relative to it */
    char *dir = strdup(file);
    char *slash = dir ? strrchr(dir, '/') : NULL;
    if (slash)
        *slash = '\0';
    out.main_dir = slash ? dir : "";
    size_t nlib = 0;
    const char *osp = getenv("OPENSCADPATH");
    char *ospcopy = osp ? strdup(osp) : NULL;
    for (char *t = ospcopy ? strtok(ospcopy, ":") : NULL; t && nlib < 255; t = strtok(NULL, ":"))
        libpath[nlib++] = t;
    opt.defines = g.defines;
    opt.ndefines = g.ndef;
    opt.libpath = libpath;
    opt.nlibpath = nlib;
    opt.on_message = on_message;
    opt.ctx = &out;
    CsgMem mem = {0};
    mem.limit = g.mem_mib << 20;
    opt.max_memory = mem.limit;
    /* the echo log lives beside the scene, under the same limit */
    out.logmem.limit = mem.limit ? mem.limit : (size_t)8 << 30;
    CsgScene *scene = NULL;
    int rc = lang_run(file, &opt, &mem, &scene);
    rc = check_stdout(rc);
    if (out.keep_log && out.log_lost) {
        fprintf(stderr, "qcsg: error: the echo log passed the memory limit (%zu MiB; raise it "
                "with --max-memory): '%s' is not written\n", out.logmem.limit >> 20, outpath);
        if (rc == LANG_OK)
            rc = LANG_EX_SCENE;
    } else if (out.keep_log && (rc == LANG_OK || rc == LANG_EX_SCENE)) {
        if (write_atomic(outpath, put_log, &out) != 0 && rc == LANG_OK)
            rc = LANG_EX_IO;
    }
    if (rc == LANG_OK && dump)
        if (write_atomic(outpath ? outpath : "-", put_csg, scene) != 0)
            rc = LANG_EX_IO;
    csg_scene_free(scene);
    csg_mem_free(&out.logmem, out.log, out.logcap);
    free(dir);
    free(ospcopy);
    free(g.defines);
    free(libpath);
    return rc;
}

/* The command runs on a thread of its own with a large stack: building the world and the
 * POV-Ray export walk the scene's tree recursively, and a tree may nest
 * CSG_MAX_DEPTH levels (the default 8 MiB stack ends near 10,000).  The export takes the
 * most, about 1.1 KiB a level (110 MiB at the limit; two to three times that under
 * AddressSanitizer).  The stack is reserved, not committed: its pages are touched only as
 * deep as a tree goes. */
enum { CLI_STACK_MIB = 1024 };

typedef struct MainJob { int argc; char **argv; int rc; } MainJob;

static void *main_thread(void *arg)
{
    MainJob *j = arg;
    j->rc = qcsg_main(j->argc, j->argv);
    return NULL;
}

int main(int argc, char **argv)
{
    MainJob j = {argc, argv, 0};
    pthread_attr_t attr;
    pthread_t th;
    bool init = pthread_attr_init(&attr) == 0;
    if (init && pthread_attr_setstacksize(&attr, (size_t)CLI_STACK_MIB << 20) == 0 &&
        pthread_create(&th, &attr, main_thread, &j) == 0) {
        pthread_join(th, NULL);
    } else {
        j.rc = qcsg_main(argc, argv);  /* no thread: a shallower limit, the same commands */
    }
    if (init)
        pthread_attr_destroy(&attr);
    return j.rc;
}
