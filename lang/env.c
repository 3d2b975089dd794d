/* env.c - scopes: variable bindings, and the lookup of functions and modules along the
 * lexical chain, then in the files a scope's file `use`s. */
#include "interp.h"

#include <string.h>

Env *env_new(Lang *L, Env *parent, Env *dyn, const Block *block)
{
    Env *e = csg_mem_realloc(L->mem, NULL, 0, sizeof *e);
    if (!e)
        lang_oom(L, (Span){0});
    memset(e, 0, sizeof *e);
    e->o.rc = 1;
    e->o.type = OBJ_ENV;
    e->o.next = L->objects.next;
    e->o.prev = &L->objects;
    L->objects.next->prev = &e->o;
    L->objects.next = &e->o;
    e->parent = parent ? env_retain(parent) : NULL;
    e->dyn = dyn ? env_retain(dyn) : NULL;
    e->block = block;
    return e;
}

void env_set(Lang *L, Env *e, const Atom *name, Value v)
{
    for (size_t i = 0; i < e->count; i++)
        if (e->vars[i].name == name) {
            val_release(L, e->vars[i].v);
            e->vars[i].v = v;
            return;
        }
    if (e->count == e->cap) {
        size_t ncap = e->cap ? e->cap * 2 : 4;
        Binding *n = csg_mem_realloc(L->mem, e->vars, e->cap * sizeof *n, ncap * sizeof *n);
        if (!n) {
            val_release(L, v);
            lang_oom(L, (Span){0});
        }
        e->vars = n;
        e->cap = ncap;
    }
    e->vars[e->count].name = name;
    e->vars[e->count].v = v;
    e->count++;
}

static Binding *find_here(Env *e, const Atom *name)
{
    /* newest first: a scope's later binding of a name shadows nothing, but search order
       does not matter since names are unique per scope */
    for (size_t i = e->count; i-- > 0;)
        if (e->vars[i].name == name)
            return &e->vars[i];
    return NULL;
}

Binding *env_lookup(Env *e, const Atom *name)
{
    if (name->dollar) {
        for (; e; e = e->dyn) {
            Binding *b = find_here(e, name);
            if (b)
                return b;
        }
        return NULL;
    }
    for (; e; e = e->parent) {
        Binding *b = find_here(e, name);
        if (b)
            return b;
    }
    return NULL;
}

static Env *used_env(Lang *L, const UseRef *u);

/* The function (or module) name defined in scope s itself, the last definition winning. */
static const FuncDef *func_here(const Env *s, const Atom *name)
{
    for (size_t i = s->block ? s->block->nfuncs : 0; i-- > 0;)
        if (s->block->funcs[i]->name == name)
            return s->block->funcs[i];
    return NULL;
}

static const ModDef *module_here(const Env *s, const Atom *name)
{
    for (size_t i = s->block ? s->block->nmods : 0; i-- > 0;)
        if (s->block->mods[i]->name == name)
            return s->block->mods[i];
    return NULL;
}

/* Searches the lexical chain; at a file's top level, then the files it `use`s, the last
 * use first.  use is not transitive: only a used file's own definitions are visible. */
const FuncDef *env_find_func(Lang *L, Env *e, const Atom *name, Env **def_env)
{
    for (Env *s = e; s; s = s->parent) {
        const FuncDef *f = func_here(s, name);
        if (f) {
            *def_env = s;
            return f;
        }
        for (size_t u = s->file && s->block ? s->block->nuses : 0; u-- > 0;) {
            Env *ue = used_env(L, &s->block->uses[u]);
            if (ue && (f = func_here(ue, name))) {
                *def_env = ue;
                return f;
            }
        }
    }
    return NULL;
}

const ModDef *env_find_module(Lang *L, Env *e, const Atom *name, Env **def_env)
{
    for (Env *s = e; s; s = s->parent) {
        const ModDef *m = module_here(s, name);
        if (m) {
            *def_env = s;
            return m;
        }
        for (size_t u = s->file && s->block ? s->block->nuses : 0; u-- > 0;) {
            Env *ue = used_env(L, &s->block->uses[u]);
            if (ue && (m = module_here(ue, name))) {
                *def_env = ue;
                return m;
            }
        }
    }
    return NULL;
}

/* The top-level scope of a used file: parsed and its assignments evaluated once, on first
 * use.  Its geometry and echoes never run. */
static Env *used_env(Lang *L, const UseRef *u)
{
    for (size_t i = 0; i < L->nsources; i++) {
        Source *s = L->sources[i];
        if (s->used && strcmp(s->path, u->path) == 0)
            return s->env;  /* NULL while it is being loaded: a use cycle finds nothing */
    }
    size_t len;
    const char *err = NULL;
    char *text = source_read(L, u->path, &len, &err);
    if (!text) {
        warn(L, u->span, "Can't open library '%s': %s", u->path, err);
        return NULL;
    }
    uint32_t f = source_add(L, u->path, u->path, text, len);
    Source *s = L->sources[f];
    s->used = true;
    bool was = L->evaluating;
    L->evaluating = false;
    s->block = parse_file(L, f);
    L->evaluating = was;
    if (L->nerrors) {
        /* a syntax error in a library stops the run, as in the main file; the errors are
           already reported, so only the place of the use is added */
        diag_at(L, LANG_NOTE, u->span, "used from here");
        longjmp(*L->bail, 1);
    }
    Env *e = env_new(L, L->builtins, L->builtins, s->block);
    e->file = s;
    for (size_t i = 0; i < s->block->nassigns; i++) {
        const Assign *a = &s->block->assigns[i];
        env_set(L, e, a->name, eval_expr(L, a->expr, e));
    }
    s->env = e;  /* owned by the source; released at the end of the run */
    return e;
}
