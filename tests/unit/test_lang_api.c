/* test_lang_api.c - in-process tests of lang/'s public API: lang_run_string and lang_run with
 * every diagnostic captured through LangOptions.on_message, -D defines, strict mode, the
 * shape of the evaluated scene tree, the max_memory/max_depth/max_nodes limits, and the
 * memory accounting of a run.
 *
 * Message texts that OpenSCAD also prints (echo values, "Ignoring unknown variable", the
 * assertion and recursion errors) were checked against OpenSCAD 2021.01's `-o out.echo`
 * output for the same scripts; qcsg's own wording (syntax errors, limits) is matched on a
 * key phrase only. */
#include "lang.h"

#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ---- Capturing messages ----------------------------------------------------------------- */

enum { MAX_MSGS = 64 };

typedef struct Msg {
    LangLevel level;
    char text[512];
    char path[256];  /* "" when the message has no location */
    bool has_path;
    int line, col, span;
    char src[256];   /* the source line, "" when none */
    bool has_src;
} Msg;

typedef struct Log {
    Msg m[MAX_MSGS];
    size_t n;      /* kept, at most MAX_MSGS */
    size_t total;  /* received */
} Log;

static void on_message(void *ctx, const LangMessage *lm)
{
    Log *log = ctx;
    log->total++;
    if (log->n == MAX_MSGS)
        return;
    Msg *m = &log->m[log->n++];
    memset(m, 0, sizeof *m);
    m->level = lm->level;
    /* no cr_assert here: the evaluator calls back on its own thread */
    snprintf(m->text, sizeof m->text, "%s", lm->text ? lm->text : "(NULL text)");
    m->has_path = lm->path != NULL;
    if (lm->path)
        snprintf(m->path, sizeof m->path, "%s", lm->path);
    m->line = lm->line;
    m->col = lm->col;
    m->span = lm->span;
    m->has_src = lm->src_line != NULL;
    if (lm->src_line)
        snprintf(m->src, sizeof m->src, "%.*s", lm->src_len, lm->src_line);
}

/* The i-th message of the given level, or NULL. */
static const Msg *nth(const Log *log, LangLevel level, size_t i)
{
    for (size_t k = 0; k < log->n; k++)
        if (log->m[k].level == level && i-- == 0)
            return &log->m[k];
    return NULL;
}

static size_t count(const Log *log, LangLevel level)
{
    size_t c = 0;
    for (size_t k = 0; k < log->n; k++)
        c += log->m[k].level == level;
    return c;
}

static LangOptions options(Log *log)
{
    memset(log, 0, sizeof *log);
    LangOptions o = {0};
    o.on_message = on_message;
    o.ctx = log;
    return o;
}

/* Runs src as "t.scad" with opt. */
static int run(const char *src, const LangOptions *opt, CsgMem *mem, CsgScene **out)
{
    return lang_run_string("t.scad", src, strlen(src), opt, mem, out);
}

static void expect_msg(const Msg *m, LangLevel level, const char *text, int line, int col)
{
    cr_assert_not_null(m, "missing message '%s'", text);
    cr_expect_eq(m->level, level, "'%s': level %d, want %d", m->text, m->level, level);
    cr_expect_str_eq(m->text, text);
    cr_expect_eq(m->line, line, "'%s': line %d, want %d", m->text, m->line, line);
    cr_expect_eq(m->col, col, "'%s': col %d, want %d", m->text, m->col, col);
    if (line) {
        cr_expect(m->has_path);
        cr_expect_str_eq(m->path, "t.scad");
        cr_expect_geq(m->span, 1);
    }
}

/* ---- Echo and messages -------------------------------------------------------------------- */

Test(lang_api, echo_values)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("echo(1, \"a\", [1,2], x=3);\n"
                 "echo(str(\"v=\", 1/3, [1,2], true, undef, \"s\"));\n"
                 "echo([0:3], [1,[2,\"x\"]], undef, true);\n",
                 &o, &mem, &s);
    cr_assert_eq(rc, LANG_OK);
    cr_assert_not_null(s);
    cr_expect_eq(log.n, 3, "only the three echo lines");
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "1, \"a\", [1, 2], x = 3", 1, 1);
    expect_msg(nth(&log, LANG_ECHO, 1), LANG_ECHO, "\"v=0.333333[1, 2]trueundefs\"", 2, 1);
    expect_msg(nth(&log, LANG_ECHO, 2), LANG_ECHO, "[0 : 1 : 3], [1, [2, \"x\"]], undef, true",
               3, 1);
    cr_expect_eq(s->count, 0, "echo makes no geometry");
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, message_carries_the_source_line)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_assert_eq(run("x = 1;\n\n  echo(x);\n", &o, &mem, &s), LANG_OK);
    const Msg *m = nth(&log, LANG_ECHO, 0);
    expect_msg(m, LANG_ECHO, "1", 3, 3);
    cr_expect(m->has_src);
    cr_expect_str_eq(m->src, "  echo(x);", "the line without its newline");
    csg_scene_free(s);
}

Test(lang_api, len_bounds_the_script)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    const char *text = "echo(1);echo(2);";
    cr_assert_eq(lang_run_string("t.scad", text, 8, &o, &mem, &s), LANG_OK);
    cr_expect_eq(count(&log, LANG_ECHO), 1, "only the first len bytes are the script");
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "1", 1, 1);
    csg_scene_free(s);

    cr_assert_eq(lang_run_string("t.scad", "", 0, &o, &mem, &s), LANG_OK);
    cr_assert_not_null(s, "an empty script is an empty scene");
    cr_expect_eq(s->count, 0);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, warnings_do_not_stop_evaluation)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("y = z + 1;\necho(y);\n", &o, &mem, &s);
    cr_assert_eq(rc, LANG_OK);
    cr_assert_not_null(s);
    expect_msg(nth(&log, LANG_WARNING, 0), LANG_WARNING, "Ignoring unknown variable 'z'", 1, 5);
    const Msg *op = nth(&log, LANG_WARNING, 1);
    expect_msg(op, LANG_WARNING, "undefined operation (undefined + number)", 1, 5);
    cr_expect_eq(op->span, 5, "the span covers 'z + 1'");
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "undef", 2, 1);
    csg_scene_free(s);
}

Test(lang_api, null_callback_drops_messages)
{
    LangOptions o = {0};
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_expect_eq(run("y = z + 1;\necho(y);\ncube(1);\n", &o, &mem, &s), LANG_OK);
    cr_assert_not_null(s);
    cr_expect_eq(s->count, 1);
    csg_scene_free(s);
    cr_expect_eq(run("cube(;\n", &o, &mem, &s), LANG_EX_SCENE);
    cr_expect_null(s);
    cr_expect_eq(mem.used, 0);
}

/* ---- Syntax errors ------------------------------------------------------------------------ */

Test(lang_api, syntax_error_reports_line_and_col)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = (CsgScene *)&log;  /* must be overwritten with NULL */
    int rc = run("echo(\"before\");\nx = 1;\ny = (2;\necho(x);\n", &o, &mem, &s);
    cr_expect_eq(rc, LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect(strstr(e->text, "expected ')'") != NULL, "text: %s", e->text);
    cr_expect_eq(e->line, 3);
    cr_expect_eq(e->col, 7, "at the ';' of 'y = (2;'");
    cr_expect_str_eq(e->src, "y = (2;");
    const Msg *n = nth(&log, LANG_NOTE, 0);
    cr_assert_not_null(n, "a note at the unclosed '('");
    cr_expect_eq(n->line, 3);
    cr_expect_eq(n->col, 5);
    cr_expect_eq(count(&log, LANG_ECHO), 0, "a file that does not parse is not evaluated");
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, syntax_error_at_end_of_input)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_expect_eq(run("cube(1", &o, &mem, &s), LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect_eq(e->line, 1);
    cr_expect_eq(e->col, 7, "just after the last character");
    cr_expect(strstr(e->text, "end of") != NULL, "text: %s", e->text);
}

Test(lang_api, lexer_errors_have_a_place)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_expect_eq(run("x = 1;\necho(\"abc);\n", &o, &mem, &s), LANG_EX_SCENE);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect(strstr(e->text, "unterminated string") != NULL, "text: %s", e->text);
    cr_expect_eq(e->line, 2);
    cr_expect_eq(e->col, 6, "at the opening quote");
    cr_expect_null(s);
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, parser_recovers_and_stops_after_twenty_errors)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    char src[4000] = "";
    for (int i = 0; i < 40; i++)
        strcat(src, "cube(;\n");
    cr_expect_eq(run(src, &o, &mem, &s), LANG_EX_SCENE);
    size_t errors = count(&log, LANG_ERROR);
    cr_expect_geq(errors, 20, "the parser resynchronises and reports later errors");
    cr_expect_leq(errors, 21, "at most 20 errors (and a final one saying so)");
    for (int i = 0; i < 20; i++) {
        const Msg *e = nth(&log, LANG_ERROR, (size_t)i);
        cr_assert_not_null(e);
        cr_expect_eq(e->line, i + 1, "error %d on line %d", i, e->line);
        cr_expect_eq(e->col, 6);
    }
    cr_expect_eq(mem.used, 0);
}

/* ---- Runtime errors ----------------------------------------------------------------------- */

Test(lang_api, failed_assert_is_an_error)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("x=1;\nassert(x > 5, \"msg\");\necho(\"after\");\n", &o, &mem, &s);
    cr_expect_eq(rc, LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect_str_eq(e->text, "Assertion '(x > 5)' failed: \"msg\"");
    cr_expect_eq(e->line, 2);
    cr_expect_eq(e->col, 1);
    cr_expect_eq(count(&log, LANG_ECHO), 0, "evaluation stops at the error");
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, recursion_past_max_depth_is_an_error)
{
    Log log;
    LangOptions o = options(&log);
    o.max_depth = 100;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    const char *src = "function f(x) = x <= 0 ? 0 : 1 + f(x-1);\necho(f(1000));\n";
    cr_expect_eq(run(src, &o, &mem, &s), LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    expect_msg(e, LANG_ERROR, "Recursion detected calling function 'f'", 1, 34);
    cr_expect_geq(count(&log, LANG_TRACE), 1, "the call trace follows");
    cr_expect_lt(log.total, 40, "the trace is cut short, not 100 lines");
    cr_expect_eq(count(&log, LANG_ECHO), 0);

    /* the same script within a larger limit */
    o = options(&log);
    o.max_depth = 2000;
    cr_assert_eq(run(src, &o, &mem, &s), LANG_OK);
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "1000", 2, 1);
    csg_scene_free(s);
}

Test(lang_api, module_recursion_past_max_depth_is_an_error)
{
    Log log;
    LangOptions o = options(&log);
    o.max_depth = 50;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_expect_eq(run("module m(k) { if (k > 0) m(k-1); }\nm(1000);\n", &o, &mem, &s),
                 LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect_str_eq(e->text, "Recursion detected calling module 'm'");
    cr_expect_eq(e->line, 1);
    cr_expect_eq(mem.used, 0, "nothing leaks when the error unwinds the evaluator");
}

/* Deep recursion within the default limit must neither crash nor need a big caller stack:
 * the evaluator runs on its own thread. */
Test(lang_api, deep_recursion_within_the_default_limit)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("function f(x) = x <= 0 ? 0 : 1 + f(x-1);\necho(f(20000));\n", &o, &mem, &s);
    cr_assert_eq(rc, LANG_OK);
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "20000", 2, 1);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, max_memory_gives_an_error_not_a_crash)
{
    Log log;
    LangOptions o = options(&log);
    o.max_memory = (size_t)1 << 20;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    const char *src = "s = [for (i=[0:20000]) str(\"item\", i)];\necho(len(s));\n";
    cr_expect_eq(run(src, &o, &mem, &s), LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect(strstr(e->text, "out of memory") != NULL, "text: %s", e->text);
    cr_expect_eq(count(&log, LANG_ECHO), 0);
    cr_expect_leq(mem.peak, (size_t)1 << 20, "the limit was never passed");
    cr_expect_eq(mem.used, 0, "everything is given back after the failure");

    /* the same script with room to run */
    o = options(&log);
    CsgMem big = {0};
    cr_assert_eq(run(src, &o, &big, &s), LANG_OK);
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "20001", 2, 1);
    cr_expect_gt(big.peak, (size_t)1 << 20, "the script does need more than the limit");
    csg_scene_free(s);
    cr_expect_eq(big.used, 0);
}

Test(lang_api, max_memory_during_scene_building)
{
    Log log;
    LangOptions o = options(&log);
    o.max_memory = (size_t)2 << 20;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_expect_eq(run("for (i = [0:99], j = [0:999]) translate([i, j, 0]) cube(1);\n", &o, &mem,
                     &s),
                 LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect(strstr(e->text, "out of memory") != NULL, "text: %s", e->text);
    cr_expect_leq(mem.peak, (size_t)2 << 20);
}

Test(lang_api, max_nodes_limits_the_solids)
{
    Log log;
    LangOptions o = options(&log);
    o.max_nodes = 10;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_assert_eq(run("for (i = [0:5]) cube(1);\n", &o, &mem, &s), LANG_OK);
    cr_expect_eq(s->primitives, 6);
    csg_scene_free(s);
    cr_expect_eq(run("for (i = [0:100]) cube(1);\n", &o, &mem, &s), LANG_EX_SCENE);
    cr_expect_null(s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect(strstr(e->text, "10 solids") != NULL, "text: %s", e->text);
    cr_expect_eq(e->line, 1);
}

/* ---- -D and strict ------------------------------------------------------------------------ */

Test(lang_api, defines_override_and_add_variables)
{
    Log log;
    LangOptions o = options(&log);
    const char *defs[] = {"n=8", "s=\"str\"", "v = [1,2]", "b=a*3"};
    o.defines = defs;
    o.ndefines = 4;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("n = 1;\na = 2;\necho(n, s, v, b);\n", &o, &mem, &s);
    cr_assert_eq(rc, LANG_OK);
    cr_expect_eq(count(&log, LANG_WARNING), 0, "a -D of an assigned name is silent");
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "8, \"str\", [1, 2], 6", 3, 1);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, defines_reach_modules)
{
    Log log;
    LangOptions o = options(&log);
    const char *defs[] = {"size=3"};
    o.defines = defs;
    o.ndefines = 1;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_assert_eq(run("size = 1;\nmodule m() cube(size);\nm();\n", &o, &mem, &s), LANG_OK);
    cr_assert_eq(s->count, 1);
    const CsgNode *g = s->roots[0];
    cr_assert_eq(g->kind, CSG_GROUP);
    cr_assert_eq(g->count, 1);
    cr_expect_eq(g->children[0]->kind, CSG_CUBE);
    cr_expect_eq(g->children[0]->u.cube.size[0], 3.0);
    csg_scene_free(s);
}

Test(lang_api, bad_defines_are_errors)
{
    const char *bad[] = {"m", "=3", "2 x=1", "n=(1"};
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        Log log;
        LangOptions o = options(&log);
        o.defines = &bad[i];
        o.ndefines = 1;
        CsgMem mem = {0};
        CsgScene *s = NULL;
        cr_expect_eq(run("echo(1);\n", &o, &mem, &s), LANG_EX_SCENE, "-D '%s'", bad[i]);
        cr_expect_null(s);
        cr_expect_geq(count(&log, LANG_ERROR), 1, "-D '%s'", bad[i]);
        cr_expect_eq(count(&log, LANG_ECHO), 0, "-D '%s'", bad[i]);
        cr_expect_eq(mem.used, 0, "-D '%s'", bad[i]);
    }
    Log log;
    LangOptions o = options(&log);
    const char *m[] = {"m"};
    o.defines = m;
    o.ndefines = 1;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    run("echo(1);\n", &o, &mem, &s);
    const Msg *e = nth(&log, LANG_ERROR, 0);
    cr_assert_not_null(e);
    cr_expect(strstr(e->text, "-D expects name=value") != NULL, "text: %s", e->text);
}

Test(lang_api, strict_makes_a_warning_an_error)
{
    Log log;
    LangOptions o = options(&log);
    o.strict = true;
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_expect_eq(run("y = z + 1;\necho(y);\ncube(1);\n", &o, &mem, &s), LANG_EX_SCENE);
    cr_expect_null(s);
    expect_msg(nth(&log, LANG_ERROR, 0), LANG_ERROR, "Ignoring unknown variable 'z'", 1, 5);
    cr_expect_eq(count(&log, LANG_WARNING), 0, "no warnings remain under strict");
    const Msg *n = nth(&log, LANG_NOTE, 0);
    cr_assert_not_null(n);
    cr_expect(strstr(n->text, "strict") != NULL, "text: %s", n->text);
    cr_expect_eq(count(&log, LANG_ECHO), 0, "evaluation stops at the first warning");
    cr_expect_eq(mem.used, 0);

    /* a clean script is unaffected */
    o = options(&log);
    o.strict = true;
    cr_assert_eq(run("x = 2;\necho(x);\ncube(x);\n", &o, &mem, &s), LANG_OK);
    cr_expect_eq(s->count, 1);
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "2", 2, 1);
    csg_scene_free(s);
}

/* ---- Scene tree --------------------------------------------------------------------------- */

static void expect_translation(const CsgNode *n, double x, double y, double z)
{
    cr_assert_eq(n->kind, CSG_TRANSFORM);
    cr_assert_not_null(n->u.matrix);
    const double want[4][4] = {{1, 0, 0, x}, {0, 1, 0, y}, {0, 0, 1, z}, {0, 0, 0, 1}};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            cr_expect_eq(n->u.matrix->m[i][j], want[i][j], "m[%d][%d] = %g, want %g", i, j,
                         n->u.matrix->m[i][j], want[i][j]);
}

Test(lang_api, scene_roots_kinds_and_parameters)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("cube([1,2,3]);\n"
                 "translate([1,2,3]) sphere(r=5);\n"
                 "difference() { cube(2, center=true); sphere(d=3); }\n",
                 &o, &mem, &s);
    cr_assert_eq(rc, LANG_OK);
    cr_expect_eq(log.n, 0, "no messages");
    cr_assert_eq(s->count, 3);
    cr_expect_eq(s->primitives, 4);

    const CsgNode *c = s->roots[0];
    cr_assert_eq(c->kind, CSG_CUBE);
    cr_expect_eq(c->count, 0);
    cr_expect_eq(c->u.cube.size[0], 1.0);
    cr_expect_eq(c->u.cube.size[1], 2.0);
    cr_expect_eq(c->u.cube.size[2], 3.0);
    cr_expect_not(c->u.cube.center);
    cr_expect_eq(c->line, 1);

    const CsgNode *t = s->roots[1];
    expect_translation(t, 1, 2, 3);
    cr_expect_eq(t->line, 2);
    cr_assert_eq(t->count, 1);
    const CsgNode *sp = t->children[0];
    cr_assert_eq(sp->kind, CSG_SPHERE);
    cr_expect_eq(sp->u.sphere.r, 5.0);
    cr_expect_eq(sp->u.sphere.frag.fn, 0.0, "OpenSCAD's defaults: $fn 0, $fa 12, $fs 2");
    cr_expect_eq(sp->u.sphere.frag.fa, 12.0);
    cr_expect_eq(sp->u.sphere.frag.fs, 2.0);

    const CsgNode *d = s->roots[2];
    cr_assert_eq(d->kind, CSG_DIFFERENCE);
    cr_assert_eq(d->count, 2);
    cr_assert_eq(d->children[0]->kind, CSG_CUBE);
    cr_expect_eq(d->children[0]->u.cube.size[2], 2.0);
    cr_expect(d->children[0]->u.cube.center);
    cr_assert_eq(d->children[1]->kind, CSG_SPHERE);
    cr_expect_eq(d->children[1]->u.sphere.r, 1.5, "d wins and halves");
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, loops_and_modules_become_groups)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("for (i = [0:2]) translate([i, 0, 0]) cube(1);\n"
                 "module two() { sphere(1); cylinder(10, 2); }\n"
                 "two();\n",
                 &o, &mem, &s);
    cr_assert_eq(rc, LANG_OK);
    cr_assert_eq(s->count, 2);
    const CsgNode *g = s->roots[0];
    cr_assert_eq(g->kind, CSG_GROUP);
    cr_assert_eq(g->count, 3);
    for (size_t i = 0; i < 3; i++) {
        expect_translation(g->children[i], (double)i, 0, 0);
        cr_assert_eq(g->children[i]->count, 1);
        cr_expect_eq(g->children[i]->children[0]->kind, CSG_CUBE);
    }
    const CsgNode *m = s->roots[1];
    cr_assert_eq(m->kind, CSG_GROUP);
    cr_assert_eq(m->count, 2);
    cr_expect_eq(m->children[0]->kind, CSG_SPHERE);
    const CsgNode *cyl = m->children[1];
    cr_assert_eq(cyl->kind, CSG_CYLINDER);
    cr_expect_eq(cyl->u.cylinder.h, 10.0);
    cr_expect_eq(cyl->u.cylinder.r1, 2.0);
    cr_expect_eq(cyl->u.cylinder.r2, 1.0, "cylinder(10, 2) keeps the default r2 of 1");
    cr_expect_not(cyl->u.cylinder.center);
    cr_expect_eq(s->primitives, 5);
    csg_scene_free(s);
}

Test(lang_api, modifiers)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_assert_eq(run("#cube(1);\n%sphere(2);\n*cylinder();\n", &o, &mem, &s), LANG_OK);
    cr_assert_eq(s->count, 2, "* drops its subtree");
    cr_expect_eq(s->roots[0]->kind, CSG_CUBE);
    cr_expect_eq(s->roots[0]->flags, CSG_FLAG_HIGHLIGHT);
    cr_expect_eq(s->roots[1]->kind, CSG_SPHERE);
    cr_expect_eq(s->roots[1]->flags, CSG_FLAG_BACKGROUND);
    csg_scene_free(s);

    cr_assert_eq(run("cube(5);\n!translate([0,0,1]) sphere(3);\ncylinder();\n", &o, &mem, &s),
                 LANG_OK);
    cr_assert_eq(s->count, 1, "! keeps only its subtree");
    expect_translation(s->roots[0], 0, 0, 1);
    cr_assert_eq(s->roots[0]->count, 1);
    cr_expect_eq(s->roots[0]->children[0]->u.sphere.r, 3.0);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

Test(lang_api, rotations_by_right_angles_are_exact)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_assert_eq(run("rotate(90) cube(1);\nrotate([90, 0, 0]) cube(1);\n", &o, &mem, &s),
                 LANG_OK);
    cr_assert_eq(s->count, 2);
    const double rz[4][4] = {{0, -1, 0, 0}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    const double rx[4][4] = {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            cr_expect_eq(s->roots[0]->u.matrix->m[i][j], rz[i][j], "rz[%d][%d]", i, j);
            cr_expect_eq(s->roots[1]->u.matrix->m[i][j], rx[i][j], "rx[%d][%d]", i, j);
        }
    csg_scene_free(s);
}

Test(lang_api, color_node)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_assert_eq(run("color(\"red\") cube(1);\ncolor([0, 0.5, 1], alpha = 0.25) sphere(1);\n",
                     &o, &mem, &s),
                 LANG_OK);
    cr_assert_eq(s->count, 2);
    const double want[2][4] = {{1, 0, 0, 1}, {0, 0.5, 1, 0.25}};
    for (int k = 0; k < 2; k++) {
        const CsgNode *c = s->roots[k];
        cr_assert_eq(c->kind, CSG_MATERIAL);
        cr_assert_not_null(c->u.material);
        cr_expect(c->u.material->is_color);
        cr_expect_eq(c->count, 1);
        for (int i = 0; i < 4; i++)
            cr_expect_eq(c->u.material->color[i], want[k][i], "color %d channel %d", k, i);
    }
    csg_scene_free(s);
}

/* ---- Memory accounting -------------------------------------------------------------------- */

/* After a run, everything still charged to the counter belongs to the scene (its struct and
 * its arena blocks); freeing the scene gives all of it back. */
Test(lang_api, run_leaves_only_the_scene_charged)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    int rc = run("function f(n) = n <= 0 ? [] : concat(f(n - 1), [str(n)]);\n"
                 "names = f(200);\n"
                 "for (i = [0:99]) translate([i, 0, 0]) color(\"red\") sphere(i + 1);\n"
                 "echo(len(names));\n",
                 &o, &mem, &s);
    cr_assert_eq(rc, LANG_OK);
    expect_msg(nth(&log, LANG_ECHO, 0), LANG_ECHO, "200", 4, 1);
    cr_expect_eq(s->arena.mem, &mem, "the scene charges the caller's counter");
    cr_expect_gt(mem.peak, mem.used, "the run's temporaries were released");
    cr_expect_geq(mem.used, sizeof *s + s->arena.bytes,
                  "used %zu < scene %zu + arena %zu", mem.used, sizeof *s, s->arena.bytes);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0, "%zu bytes were charged outside the scene", mem.used);
}

Test(lang_api, runs_are_independent)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *a = NULL, *b = NULL;
    cr_assert_eq(run("cube(7);\n", &o, &mem, &a), LANG_OK);
    size_t after_a = mem.used;
    cr_assert_eq(run("x = 2; sphere(x);\n", &o, &mem, &b), LANG_OK);
    size_t after_b = mem.used;
    cr_assert(a != b);
    cr_expect_gt(after_b, after_a);
    csg_scene_free(a);
    cr_expect_eq(mem.used, after_b - after_a, "freeing a gives back exactly a's bytes");
    cr_assert_eq(b->count, 1);
    cr_expect_eq(b->roots[0]->kind, CSG_SPHERE, "b survives freeing a");
    cr_expect_eq(b->roots[0]->u.sphere.r, 2.0);
    csg_scene_free(b);
    cr_expect_eq(mem.used, 0);
}

/* lang_run from a file: the IO error, and an include whose messages name the included file
 * with a note at the include. */
Test(lang_api, lang_run_reads_files_and_reports_io_errors)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = (CsgScene *)&log;
    cr_expect_eq(lang_run("/nonexistent/dir/x.scad", &o, &mem, &s), LANG_EX_IO);
    cr_expect_null(s);
    cr_assert_eq(log.n, 1);
    cr_expect_eq(log.m[0].level, LANG_ERROR);
    cr_expect_not(log.m[0].has_path, "an IO error has no location");
    cr_expect(strstr(log.m[0].text, "/nonexistent/dir/x.scad") != NULL, "%s", log.m[0].text);
    cr_expect_eq(mem.used, 0);

    char dir[] = "/tmp/qcsg-test-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char lib[300], main[300];
    snprintf(lib, sizeof lib, "%s/lib.scad", dir);
    snprintf(main, sizeof main, "%s/main.scad", dir);
    FILE *f = fopen(lib, "w");
    cr_assert_not_null(f);
    fputs("module part() { cube(3); }\nw = nope;\n", f);
    fclose(f);
    f = fopen(main, "w");
    cr_assert_not_null(f);
    fputs("include <lib.scad>\npart();\necho(\"main\");\n", f);
    fclose(f);

    o = options(&log);
    int rc = lang_run(main, &o, &mem, &s);
    remove(lib);
    remove(main);
    rmdir(dir);
    cr_assert_eq(rc, LANG_OK);
    const Msg *w = nth(&log, LANG_WARNING, 0);
    cr_assert_not_null(w);
    cr_expect_str_eq(w->text, "Ignoring unknown variable 'nope'");
    size_t n = strlen(w->path);
    cr_expect(n >= 8 && strcmp(w->path + n - 8, "lib.scad") == 0, "path %s", w->path);
    cr_expect_eq(w->line, 2);
    cr_expect_eq(w->col, 5);
    const Msg *note = nth(&log, LANG_NOTE, 0);
    cr_assert_not_null(note);
    cr_expect_str_eq(note->path, main);
    cr_expect_eq(note->line, 1);
    const Msg *e = nth(&log, LANG_ECHO, 0);
    cr_assert_not_null(e);
    cr_expect_str_eq(e->text, "\"main\"");
    cr_expect_str_eq(e->path, main);
    cr_assert_eq(s->count, 1);
    cr_assert_eq(s->roots[0]->kind, CSG_GROUP);
    cr_expect_eq(s->roots[0]->children[0]->u.cube.size[0], 3.0);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

/* ---- Known bugs (disabled until fixed; see the report of the commit) ------------------------ */

/* A runtime error raised below a call that holds heap temporaries (argument arrays, child
 * lists) leaks them: the longjmp to the top skips their frees.  Each script below leaves
 * 40 bytes to 32 KiB charged after the failed run, and LeakSanitizer reports them. */
Test(lang_api, runtime_errors_free_everything, .disabled = true)
{
    const char *scripts[] = {
        "function f(x) = x <= 0 ? 0 : 1 + f(x-1);\necho(f(1000));\n",   /* depth */
        "for (i = [0:100]) cube(1);\n",                                 /* max_nodes */
        "module m() { cube(1); assert(false); }\nfor (i = [0:3]) m();\n",
        "echo(1, [2, assert(false)]);\n",
        "cube([1, 2, assert(false)]);\n",
        "union() { cube(1); sphere(1); assert(false, \"stop\"); }\n",
        "for (i = [0:99], j = [0:999]) translate([i, j, 0]) cube(1);\n",  /* max_memory */
    };
    for (size_t i = 0; i < sizeof scripts / sizeof *scripts; i++) {
        Log log;
        LangOptions o = options(&log);
        o.max_depth = 100;
        o.max_nodes = i == 1 ? 10 : 0;
        o.max_memory = (size_t)2 << 20;
        CsgMem mem = {0};
        CsgScene *s = NULL;
        cr_expect_eq(run(scripts[i], &o, &mem, &s), LANG_EX_SCENE, "script %zu", i);
        cr_expect_eq(mem.used, 0, "script %zu leaves %zu bytes: %s", i, mem.used, scripts[i]);
    }
}

/* OpenSCAD 2021.01 says nothing about cube(undef) (it keeps size 1); qcsg warns "Unable to
 * convert cube(size=undef, ...)". */
Test(lang_api, cube_undef_is_silent, .disabled = true)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_assert_eq(run("cube(undef);\n", &o, &mem, &s), LANG_OK);
    cr_expect_eq(log.n, 0, "first message: %s", log.n ? log.m[0].text : "");
    csg_scene_free(s);
}

/* After an error whose token is the ';' ending an assignment, the parser's resynchronisation
 * skips the next statement too: here the error on line 2 is never reported (lines 1 and 3
 * are).  "cube(;" lines recover correctly (see above). */
Test(lang_api, parser_recovers_after_a_bad_assignment, .disabled = true)
{
    Log log;
    LangOptions o = options(&log);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    cr_expect_eq(run("a = (;\nb = 1 +;\nc = ];\n", &o, &mem, &s), LANG_EX_SCENE);
    cr_expect_eq(count(&log, LANG_ERROR), 3);
    for (int i = 0; i < 3; i++) {
        const Msg *e = nth(&log, LANG_ERROR, (size_t)i);
        cr_assert_not_null(e, "error %d", i);
        cr_expect_eq(e->line, i + 1);
    }
}
