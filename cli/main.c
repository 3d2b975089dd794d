/* main.c - the qcsg command line: the only code that ties lang/, csg/ and render/ together.
 * Parses options, runs the language, prints diagnostics to stderr in the compiler's format
 * (and ECHO lines to stdout), and writes outputs atomically. */
#include "csg.h"
#include "lang.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define QCSG_VERSION "0.1.0"

static const char usage[] =
    "usage: qcsg COMMAND [options] FILE\n"
    "       qcsg FILE -o OUT.echo|OUT.csg [options]\n"
    "\n"
    "commands:\n"
    "  check FILE       parse and evaluate; print ECHO lines, warnings and errors\n"
    "  dump FILE        print the evaluated tree in OpenSCAD's .csg format\n"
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
    bool color;
    char *log;          /* OpenSCAD-format echo log being collected */
    size_t loglen, logcap;
    bool keep_log;
    const char *main_dir;  /* messages in the log name files relative to it */
} Out;

static void log_add(Out *o, const char *s, size_t n)
{
    if (!o->keep_log)
        return;
    if (o->loglen + n + 1 > o->logcap) {
        size_t ncap = o->logcap ? o->logcap * 2 : 4096;
        while (ncap < o->loglen + n + 1)
            ncap *= 2;
        char *p = csg_mem_realloc(NULL, o->log, o->logcap, ncap);
        if (!p) {
            o->keep_log = false;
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
    const char *nl = strchr(m->text, '\n');
    int head = nl ? (int)(nl - m->text) : (int)strlen(m->text);
    if (m->level == LANG_ECHO || !m->path)
        n = snprintf(line, sizeof line, "%s%s\n", prefix[m->level], m->text);
    else  /* the location goes after the first line of a multi-line message */
        n = snprintf(line, sizeof line, "%s%.*s in file %s, line %d%s\n", prefix[m->level],
                     head, m->text, rel(o, m->path), m->line, nl ? nl : "");
    if (n > 0)
        log_add(o, line, (size_t)n < sizeof line ? (size_t)n : sizeof line - 1);
}

static void on_message(void *ctx, const LangMessage *m)
{
    Out *o = ctx;
    log_message(o, m);
    if (m->level == LANG_ECHO) {
        if (!o->quiet)
            printf("ECHO: %s\n", m->text);
        return;
    }
    fflush(stdout);
    static const char *const names[] = {"echo", "warning", "deprecated", "error", "note",
                                        "note"};
    const char *level = names[m->level];
    const char *text = m->text;
    char buf[1200];
    if (m->level == LANG_TRACE) {
        snprintf(buf, sizeof buf, "%s", m->text);
        text = buf;
    }
    if (m->path && m->line)
        fprintf(stderr, "%s:%d:%d: %s: %s\n", m->path, m->line, m->col, level, text);
    else
        fprintf(stderr, "qcsg: %s: %s\n", level, text);
    if (m->src_line && m->level != LANG_TRACE) {
        fprintf(stderr, "%5d | %.*s\n      | ", m->line, m->src_len, m->src_line);
        for (int i = 1; i < m->col; i++)
            fputc(i - 1 < m->src_len && m->src_line[i - 1] == '\t' ? '\t' : ' ', stderr);
        for (int i = 0; i < m->span; i++)
            fputc(i == 0 ? '^' : '~', stderr);
        fputc('\n', stderr);
    }
}

/* Writes data to path through a temporary file renamed into place. */
static int write_atomic(const char *path, int (*fn)(FILE *, void *), void *arg)
{
    if (strcmp(path, "-") == 0)
        return fn(stdout, arg) || fflush(stdout) ? -1 : 0;
    size_t n = strlen(path) + 16;
    char *tmp = malloc(n);
    if (!tmp)
        return -1;
    snprintf(tmp, n, "%s.tmp%ld", path, (long)getpid());
    FILE *f = fopen(tmp, "wb");
    if (!f) {
        fprintf(stderr, "qcsg: error: cannot write '%s': %s\n", path, strerror(errno));
        free(tmp);
        return -1;
    }
    int rc = fn(f, arg);
    if (fclose(f) != 0)
        rc = -1;
    if (rc == 0 && rename(tmp, path) != 0)
        rc = -1;
    if (rc != 0) {
        fprintf(stderr, "qcsg: error: cannot write '%s': %s\n", path, strerror(errno));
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

static bool ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcmp(s + a - b, suffix) == 0;
}

static int usage_error(const char *fmt, const char *arg)
{
    fprintf(stderr, "qcsg: ");
    fprintf(stderr, fmt, arg);
    fprintf(stderr, "\nTry 'qcsg --help'.\n");
    return LANG_EX_USAGE;
}

static bool parse_size(const char *s, size_t *out)
{
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (errno || end == s || *end || v == 0 || s[0] == '-')
        return false;
    *out = (size_t)v;
    return true;
}

int main(int argc, char **argv)
{
    const char *cmd = NULL, *file = NULL, *outpath = NULL;
    const char **defines = calloc((size_t)argc + 1, sizeof *defines);
    const char **libpath = calloc(256, sizeof *libpath);
    if (!defines || !libpath)
        return LANG_EX_INTERNAL;
    LangOptions opt = {0};
    Out out = {0};
    size_t ndef = 0, mem_mib = 0;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
            fputs(usage, stdout);
            return 0;
        } else if (!strcmp(a, "--version")) {
            printf("qcsg %s (OpenSCAD 2021.01 language, POV-Ray 3.7 shading)\n", QCSG_VERSION);
            return 0;
        } else if (!strcmp(a, "-o") || !strcmp(a, "-D") || !strcmp(a, "--max-memory") ||
                   !strcmp(a, "--max-depth") || !strcmp(a, "--max-nodes")) {
            if (i + 1 >= argc)
                return usage_error("option '%s' needs a value", a);
            const char *v = argv[++i];
            size_t n = 0;
            if (!strcmp(a, "-o"))
                outpath = v;
            else if (!strcmp(a, "-D"))
                defines[ndef++] = v;
            else if (!parse_size(v, &n))
                return usage_error("option needs a positive whole number, got '%s'", v);
            else if (!strcmp(a, "--max-memory"))
                mem_mib = n;
            else if (!strcmp(a, "--max-depth"))
                opt.max_depth = n;
            else
                opt.max_nodes = n;
        } else if (!strncmp(a, "-D", 2) && a[2]) {
            defines[ndef++] = a + 2;
        } else if (!strcmp(a, "--strict")) {
            opt.strict = true;
        } else if (!strcmp(a, "-q") || !strcmp(a, "--quiet")) {
            out.quiet = true;
        } else if (a[0] == '-' && a[1]) {
            return usage_error("unknown option '%s'", a);
        } else if (!cmd && !file && (!strcmp(a, "check") || !strcmp(a, "dump"))) {
            cmd = a;
        } else if (!file) {
            file = a;
        } else {
            return usage_error("unexpected argument '%s'", a);
        }
    }
    if (!file)
        return usage_error("%s", cmd ? "missing FILE" : "missing COMMAND or FILE");
    bool dump = cmd && !strcmp(cmd, "dump");
    if (!cmd && !outpath)
        return usage_error("give a command (check, dump) or -o OUT.echo|OUT.csg for '%s'",
                           file);
    if (outpath && !dump && !ends_with(outpath, ".echo") && !ends_with(outpath, ".csg")) {
        if (ends_with(outpath, ".png") || ends_with(outpath, ".ppm"))
            return usage_error("'%s': rendering images is not built yet (see issue 4)",
                               outpath);
        return usage_error("cannot tell the output format of '%s' (use .echo or .csg)",
                           outpath);
    }
    if (outpath && ends_with(outpath, ".csg"))
        dump = true;
    out.keep_log = outpath && ends_with(outpath, ".echo");
    if (out.keep_log)
        out.quiet = true;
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
    opt.defines = defines;
    opt.ndefines = ndef;
    opt.libpath = libpath;
    opt.nlibpath = nlib;
    opt.on_message = on_message;
    opt.ctx = &out;
    CsgMem mem = {0};
    mem.limit = mem_mib ? mem_mib << 20 : 0;
    opt.max_memory = mem.limit;
    CsgScene *scene = NULL;
    int rc = lang_run(file, &opt, &mem, &scene);
    fflush(stdout);
    if (out.keep_log && (rc == LANG_OK || rc == LANG_EX_SCENE))
        if (write_atomic(outpath, put_log, &out) != 0 && rc == LANG_OK)
            rc = LANG_EX_IO;
    if (rc == LANG_OK && dump)
        if (write_atomic(outpath ? outpath : "-", put_csg, scene) != 0)
            rc = LANG_EX_IO;
    csg_scene_free(scene);
    csg_mem_free(NULL, out.log, out.logcap);
    free(dir);
    free(ospcopy);
    free(defines);
    free(libpath);
    return rc;
}
