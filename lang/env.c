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

/* A scope with many variables (a file of a million assignments) keeps a hash index of its
 * bindings right after them in the same block: 2 * cap slots holding binding index + 1. */
size_t env_vars_bytes(size_t cap)
{
    return cap * sizeof(Binding) + (cap >= ENV_INDEX_MIN ? 2 * cap * sizeof(uint32_t) : 0);
}

static uint32_t *env_index(const Env *e)
{
    return e->cap >= ENV_INDEX_MIN ? (uint32_t *)(void *)(e->vars + e->cap) : NULL;
}

/* The index slot for name: its binding's, or the empty one where it would go. */
static uint32_t *index_slot(const Env *e, uint32_t *idx, const Atom *name)
{
    size_t mask = 2 * e->cap - 1, h = name->hash & mask;
    while (idx[h] && e->vars[idx[h] - 1].name != name)
        h = (h + 1) & mask;
    return &idx[h];
}

static Binding *find_here(Env *e, const Atom *name)
{
    uint32_t *idx = env_index(e);
    if (idx) {
        uint32_t k = *index_slot(e, idx, name);
        return k ? &e->vars[k - 1] : NULL;
    }
    for (size_t i = e->count; i-- > 0;)  /* names are unique per scope */
        if (e->vars[i].name == name)
            return &e->vars[i];
    return NULL;
}

static void grow_vars(Lang *L, Env *e, Value pending)
{
    size_t ncap = e->cap ? e->cap * 2 : 4;
    Binding *n = csg_mem_realloc(L->mem, e->vars, env_vars_bytes(e->cap), env_vars_bytes(ncap));
    if (!n) {
        val_release(L, pending);
        lang_oom(L, (Span){0});
    }
    e->vars = n;
    e->cap = ncap;
    uint32_t *idx = env_index(e);
    if (!idx)
        return;
    memset(idx, 0, 2 * ncap * sizeof *idx);
    for (size_t i = 0; i < e->count; i++)
        *index_slot(e, idx, e->vars[i].name) = (uint32_t)i + 1;
}

void env_set(Lang *L, Env *e, const Atom *name, Value v)
{
    Binding *b = find_here(e, name);
    if (b) {
        val_release(L, b->v);
        b->v = v;
        return;
    }
    if (e->count == e->cap)
        grow_vars(L, e, v);
    e->vars[e->count].name = name;
    e->vars[e->count].v = v;
    e->count++;
    uint32_t *idx = env_index(e);
    if (idx)
        *index_slot(e, idx, name) = (uint32_t)e->count;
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
