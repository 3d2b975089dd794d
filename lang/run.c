/* run.c - the entry point of the language: sets up a Lang, parses the main file, applies the
 * -D definitions, evaluates the top level on a thread with a large stack, and hands the
 * scene to the caller.  Everything the run allocated besides the scene is freed here. */
#include "interp.h"

#include <math.h>
#include <pthread.h>
#include <string.h>

enum {
    DEFAULT_MAX_DEPTH = 100000,
    EVAL_STACK_MIB = 512,            /* reserved, not committed: pages are touched on use */
    EVAL_STACK_MARGIN_MIB = 16,      /* left for builtins and error reporting */
};
#define DEFAULT_MAX_MEMORY ((size_t)8 << 30)
#define DEFAULT_MAX_NODES ((size_t)50000000)

static const Atom *must(Lang *L, const char *s)
{
    const Atom *a = atom_intern(&L->atoms, s, strlen(s));
    if (!a)
        lang_oom(L, (Span){0});
    return a;
}

static void init_atoms(Lang *L, Atoms *a)
{
    a->fn = must(L, "$fn"); a->fa = must(L, "$fa"); a->fs = must(L, "$fs");
    a->t = must(L, "$t"); a->preview = must(L, "$preview");
    a->children = must(L, "$children"); a->parent_modules = must(L, "$parent_modules");
    a->vpr = must(L, "$vpr"); a->vpt = must(L, "$vpt"); a->vpd = must(L, "$vpd");
    a->vpf = must(L, "$vpf"); a->pi = must(L, "PI");
    a->x = must(L, "x"); a->y = must(L, "y"); a->z = must(L, "z");
    a->begin = must(L, "begin"); a->step = must(L, "step"); a->end = must(L, "end");
    a->intersection_for = must(L, "intersection_for"); a->for_ = must(L, "for");
    a->let = must(L, "let"); a->echo = must(L, "echo"); a->assert_ = must(L, "assert");
    a->children_mod = must(L, "children");
    a->assign = must(L, "assign"); a->child = must(L, "child");
}

static Value vec3(Lang *L, double x, double y, double z)
{
    Value v = val_vec(L, 3);
    vec_push(L, v.u.v, val_num(x));
    vec_push(L, v.u.v, val_num(y));
    vec_push(L, v.u.v, val_num(z));
    return v;
}

/* The root scope: PI and the $-variables with OpenSCAD's command-line defaults. */
static Env *make_builtins(Lang *L)
{
    const Atoms *a = L->a;
    Env *e = env_new(L, NULL, NULL, NULL);
    env_set(L, e, a->pi, val_num(M_PI));
    env_set(L, e, a->fn, val_num(0));
    env_set(L, e, a->fa, val_num(12));
    env_set(L, e, a->fs, val_num(2));
    env_set(L, e, a->t, val_num(0));
    env_set(L, e, a->preview, val_bool(true));
    env_set(L, e, a->vpr, vec3(L, 0, 0, 0));
    env_set(L, e, a->vpt, vec3(L, 0, 0, 0));
    env_set(L, e, a->vpd, val_num(500));
    env_set(L, e, a->vpf, val_num(22.5));
    return e;
}

/* -D name=expr: appended to the main file as OpenSCAD does; a name the file assigns takes
 * the -D expression at the file's first assignment, without a warning. */
static void apply_defines(Lang *L, Block *b)
{
    const LangOptions *o = L->opt;
    for (size_t i = 0; i < o->ndefines; i++) {
        const char *d = o->defines[i];
        const char *eq = strchr(d, '=');
        size_t nl = eq ? (size_t)(eq - d) : 0;
        while (nl && (d[nl - 1] == ' ' || d[nl - 1] == '\t'))
            nl--;
        bool ok = eq && nl > 0;
        for (size_t k = 0; ok && k < nl; k++) {
            char c = d[k];
            ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                 c == '_' || (c == '$' && k == 0);
        }
        if (!ok) {
            diag_at(L, LANG_ERROR, (Span){0}, "-D expects name=value, got '%s'", d);
            continue;
        }
        size_t len = strlen(eq + 1);
        char *text = csg_mem_realloc(L->mem, NULL, 0, len + 1);
        if (!text)
            lang_oom(L, (Span){0});
        memcpy(text, eq + 1, len + 1);
        char label[160];
        snprintf(label, sizeof label, "<-D %.*s>", (int)(nl > 100 ? 100 : nl), d);
        uint32_t f = source_add(L, label, label, text, len);
        Expr *e = parse_expression(L, f);
        const Atom *name = atom_intern(&L->atoms, d, nl);
        if (!e || !name)
            lang_oom(L, (Span){0});
        size_t j = 0;
        while (j < b->nassigns && b->assigns[j].name != name)
            j++;
        if (j < b->nassigns) {
            b->assigns[j].expr = e;
            continue;
        }
        Assign *na = csg_arena_alloc(&L->parse, (b->nassigns + 1) * sizeof *na);
        if (!na)
            lang_oom(L, (Span){0});
        if (b->nassigns)
            memcpy(na, b->assigns, b->nassigns * sizeof *na);
        na[b->nassigns].name = name;
        na[b->nassigns].expr = e;
        na[b->nassigns].span = e->span;
        b->assigns = na;
        b->nassigns++;
    }
}

typedef struct Job {
    Lang *L;
    uint32_t main;
    int status;
    NodeList roots;
} Job;

static void *evaluate(void *arg)
{
    Job *j = arg;
    Lang *L = j->L;
    char base;
    L->stack_base = &base;
    jmp_buf jb;
    L->bail = &jb;
    if (setjmp(jb)) {
        j->status = LANG_EX_SCENE;
        return NULL;
    }
    Block *b = parse_file(L, j->main);
    L->sources[j->main]->block = b;
    apply_defines(L, b);
    if (L->nerrors) {
        j->status = LANG_EX_SCENE;
        return NULL;
    }
    L->evaluating = true;
    L->builtins = make_builtins(L);
    Env *top = env_new(L, L->builtins, L->builtins, b);
    top->file = L->sources[j->main];
    exec_block(L, b, top, &j->roots);
    env_release(L, top);
    j->status = L->nerrors ? LANG_EX_SCENE : LANG_OK;
    return NULL;
}

/* Frees every object still alive: those an error unwound past, cycles through closures,
 * and the scopes of used files. */
static void free_all(Lang *L)
{
    Obj *o = L->objects.next;
    while (o != &L->objects) {
        Obj *next = o->next;
        size_t size = o->type == VAL_STR ? sizeof(Str) + ((Str *)o)->len + 1
                      : o->type == VAL_VEC ? sizeof(Vec)
                      : o->type == VAL_RANGE ? sizeof(Range)
                      : o->type == VAL_FUNC ? sizeof(Closure) : sizeof(Env);
        if (o->type == VAL_VEC)
            csg_mem_free(L->mem, ((Vec *)o)->items, ((Vec *)o)->cap * sizeof(Value));
        if (o->type == OBJ_ENV)
            csg_mem_free(L->mem, ((Env *)o)->vars, env_vars_bytes(((Env *)o)->cap));
        csg_mem_free(L->mem, o, size);
        o = next;
    }
    L->objects.next = L->objects.prev = &L->objects;
    csg_mem_free(L->mem, L->dead, L->capdead * sizeof *L->dead);
}

static int run(const char *name, char *text_in, size_t len, const LangOptions *opt,
               CsgMem *mem, CsgScene **out)
{
    Lang lang;
    Lang *L = &lang;
    memset(L, 0, sizeof *L);
    L->opt = opt;
    L->mem = mem;
    L->objects.next = L->objects.prev = &L->objects;
    csg_arena_init(&L->parse, mem);
    L->atoms.arena = &L->parse;
    L->atoms.mem = mem;
    L->max_depth = opt->max_depth ? opt->max_depth : DEFAULT_MAX_DEPTH;
    L->max_nodes = opt->max_nodes ? opt->max_nodes : DEFAULT_MAX_NODES;
    L->stack_budget = ((size_t)EVAL_STACK_MIB - EVAL_STACK_MARGIN_MIB) << 20;
    if (mem->limit == 0)
        mem->limit = opt->max_memory ? opt->max_memory : DEFAULT_MAX_MEMORY;
    *out = NULL;
    volatile int status = LANG_EX_INTERNAL;
    char *volatile text = text_in;  /* owned until the main source holds it */
    Atoms atoms;
    Job job = {0};
    job.L = L;
    jmp_buf jb;
    L->bail = &jb;
    if (setjmp(jb) == 0) {
        init_atoms(L, &atoms);
        L->a = &atoms;
        job.main = source_add(L, name, name, text, len);
        L->main_file = job.main;
        text = NULL;
        L->scene = csg_scene_new(mem);
        if (!L->scene)
            lang_oom(L, (Span){0});
        pthread_attr_t attr;
        pthread_t th;
        pthread_attr_init(&attr);
        pthread_attr_setstacksize(&attr, (size_t)EVAL_STACK_MIB << 20);
        if (pthread_create(&th, &attr, evaluate, &job) == 0) {
            pthread_join(th, NULL);
            status = job.status;
        } else {
            diag_at(L, LANG_ERROR, (Span){0}, "cannot start the evaluator thread");
        }
        pthread_attr_destroy(&attr);
    } else {
        status = LANG_EX_SCENE;
    }
    if (status == LANG_OK) {
        CsgScene *s = L->scene;
        NodeList *r = &job.roots;
        if (L->root_node) {
            r->items[0] = L->root_node;
            r->count = 1;
        }
        s->roots = r->count ? csg_arena_alloc(&s->arena, r->count * sizeof *s->roots) : NULL;
        /* the files' names as messages give them, for messages about nodes after the run */
        s->files = csg_arena_alloc(&s->arena, (L->nsources ? L->nsources : 1) * sizeof *s->files);
        for (size_t i = 0; s->files && i < L->nsources; i++) {
            size_t n = strlen(L->sources[i]->display) + 1;
            char *copy = csg_arena_alloc(&s->arena, n);
            if (!copy) {
                s->files = NULL;
                break;
            }
            memcpy(copy, L->sources[i]->display, n);
            s->files[i] = copy;
        }
        s->nfiles = s->files ? L->nsources : 0;
        if ((r->count && !s->roots) || !s->files) {
            diag_at(L, LANG_ERROR, (Span){0}, "out of memory");
            status = LANG_EX_SCENE;
        } else {
            if (r->count)
                memcpy(s->roots, r->items, r->count * sizeof *s->roots);
            s->count = r->count;
            *out = s;
            L->scene = NULL;
        }
    }
    nodes_fini(L, &job.roots);
    csg_scene_free(L->scene);
    free_all(L);
    for (size_t i = 0; i < L->nsources; i++)
        csg_mem_free(mem, L->sources[i]->text, L->sources[i]->len + 1);
    if (text)
        csg_mem_free(mem, text, len + 1);
    atom_table_fini(&L->atoms);
    csg_arena_fini(&L->parse);
    return status;
}

int lang_run_string(const char *name, const char *text, size_t len, const LangOptions *opt,
                    CsgMem *mem, CsgScene **out)
{
    char *copy = csg_mem_realloc(mem, NULL, 0, len + 1);
    if (!copy) {
        *out = NULL;
        return LANG_EX_INTERNAL;
    }
    memcpy(copy, text, len);
    copy[len] = '\0';
    return run(name, copy, len, opt, mem, out);
}

int lang_run(const char *path, const LangOptions *opt, CsgMem *mem, CsgScene **out)
{
    Lang tmp;
    memset(&tmp, 0, sizeof tmp);
    tmp.mem = mem;
    if (mem->limit == 0)  /* reading /dev/zero must stop somewhere */
        mem->limit = opt->max_memory ? opt->max_memory : DEFAULT_MAX_MEMORY;
    size_t len;
    const char *err = NULL;
    char *text = source_read(&tmp, path, &len, &err);
    *out = NULL;
    if (!text) {
        /* a file that does not fit the memory limit is the script's fault, not the disk's */
        bool too_big = strcmp(err, "out of memory") == 0;
        bool huge = strncmp(err, "larger than", 11) == 0;
        if (opt->on_message) {
            char msg[700];
            const char *what = strcmp(path, "-") ? path : "standard input";
            if (huge)
                snprintf(msg, sizeof msg, "cannot read '%s': it is %s", what, err);
            else if (too_big)
                snprintf(msg, sizeof msg, "cannot read '%s': it is larger than the memory "
                         "limit (%zu MiB; raise it with --max-memory)", what, mem->limit >> 20);
            else if (strcmp(path, "-") == 0)
                snprintf(msg, sizeof msg, "cannot read standard input: %s", err);
            else
                snprintf(msg, sizeof msg, "cannot read '%s': %s", path, err);
            LangMessage m = {0};
            m.level = LANG_ERROR;
            m.text = msg;
            opt->on_message(opt->ctx, &m);
        }
        return too_big || huge ? LANG_EX_SCENE : LANG_EX_IO;
    }
    return run(strcmp(path, "-") ? path : "<stdin>", text, len, opt, mem, out);
}
