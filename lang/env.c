/* env.c - scopes: variable bindings, and the lookup of functions and modules along the
 * lexical chain, then in the files a scope's file `use`s. */
#include "interp.h"

#include <string.h>

/* e->dskip from e->dyn (see struct Env); call whenever dyn is set. */
static void env_set_dskip(Env *e)
{
    Env *d = e->dyn;
    e->dskip = !d ? NULL : d->binds_dollar ? d : d->dskip;
}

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
    env_set_dskip(e);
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
    if (name->dollar && !name->lexical && !name->per_call)
        e->binds_dollar = true;
    uint32_t *idx = env_index(e);
    if (idx)
        *index_slot(e, idx, name) = (uint32_t)e->count;
}

Binding *env_local(Env *e, const Atom *name)
{
    return find_here(e, name);
}

Binding *env_lookup(Env *e, const Atom *name)
{
    if (name->dollar && !name->lexical) {
        for (; e; e = name->per_call ? e->dyn : e->dskip) {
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

static Source *used_source(Lang *L, const UseRef *u);

/* The function (or module) name defined in block b itself, the last definition winning. */
static const FuncDef *func_in(const Block *b, const Atom *name)
{
    for (size_t i = b ? b->nfuncs : 0; i-- > 0;)
        if (b->funcs[i]->name == name)
            return b->funcs[i];
    return NULL;
}

static const ModDef *module_in(const Block *b, const Atom *name)
{
    for (size_t i = b ? b->nmods : 0; i-- > 0;)
        if (b->mods[i]->name == name)
            return b->mods[i];
    return NULL;
}

/* The builtin functions whose results depend on their arguments alone (no $-variable, no
 * randomness); ORDER not needed.  Others (rands, the geometry queries, version) are not
 * counted pure. */
static bool pure_builtin(const char *name)
{
    static const char *const names[] = {
        "abs", "sign", "sin", "cos", "tan", "acos", "asin", "atan", "atan2", "floor",
        "round", "ceil", "ln", "log", "pow", "sqrt", "exp", "len", "min", "max", "norm",
        "cross", "concat", "lookup", "str", "chr", "ord", "search", "is_undef", "is_bool",
        "is_num", "is_string", "is_list", "is_function",
    };
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        if (!strcmp(names[i], name))
            return true;
    return false;
}

static bool pure_expr(const Block *b, const Expr *x);

static bool pure_args(const Block *b, const ArgList *a)
{
    for (size_t i = 0; i < a->count; i++)
        if ((a->items[i].name && a->items[i].name->dollar) || !pure_expr(b, a->items[i].expr))
            return false;
    return true;
}

/* Does x give the same value wherever a caller stands, with no echo, assert or function
 * literal?  It may not name a $-variable (the only names a caller can change) or call
 * anything but a pure builtin that file b does not redefine (b uses no other file). */
static bool pure_expr(const Block *b, const Expr *x)
{
    if (!x)
        return true;
    switch (x->kind) {
    case EX_NUM: case EX_STR: case EX_BOOL: case EX_UNDEF: return true;
    case EX_VAR: return !x->u.var->dollar;
    case EX_VEC:
        for (size_t i = 0; i < x->u.vec.count; i++)
            if (!pure_expr(b, x->u.vec.items[i]))
                return false;
        return true;
    case EX_RANGE:
        return pure_expr(b, x->u.range.begin) && pure_expr(b, x->u.range.step) &&
               pure_expr(b, x->u.range.end);
    case EX_UNARY: case EX_LC_EACH: return pure_expr(b, x->u.op.a);
    case EX_BINARY: case EX_AND: case EX_OR:
        return pure_expr(b, x->u.op.a) && pure_expr(b, x->u.op.b);
    case EX_TERNARY: case EX_LC_IF:
        return pure_expr(b, x->u.tern.cond) && pure_expr(b, x->u.tern.then) &&
               pure_expr(b, x->u.tern.els);
    case EX_CALL:
        return x->u.call.name && !x->u.call.name->dollar && !b->nuses &&
               !func_in(b, x->u.call.name) && pure_builtin(x->u.call.name->name) &&
               pure_args(b, &x->u.call.args);
    case EX_INDEX: return pure_expr(b, x->u.index.obj) && pure_expr(b, x->u.index.idx);
    case EX_MEMBER: return pure_expr(b, x->u.member.obj);
    case EX_LET: case EX_LC_FOR: case EX_LC_LET:
        return pure_args(b, &x->u.let.args) && pure_expr(b, x->u.let.body);
    case EX_LC_CFOR:
        return pure_args(b, &x->u.cfor.init) && pure_expr(b, x->u.cfor.cond) &&
               pure_args(b, &x->u.cfor.update) && pure_expr(b, x->u.cfor.body);
    default: return false;  /* function literals, echo, assert */
    }
}

/* File b's top-level assignments evaluated in order in a new scope under the builtins, with
 * dyn as its dynamic parent. */
static Env *eval_top(Lang *L, const Block *b, Env *dyn)
{
    Env *f = env_new(L, L->builtins, dyn, b);
    f->file = L->sources[b->file];
    for (size_t i = 0; i < b->nassigns; i++) {
        const Assign *a = &b->assigns[i];
        env_set(L, f, a->name, eval_expr(L, a->expr, f));
    }
    return f;
}

/* The scope of one call from e into used file s, as OpenSCAD 2021.01 makes it on every such
 * call: the file's top-level assignments evaluated afresh (their echoes and warnings again),
 * in order, with e as the dynamic parent.  So they see the caller's $-variables, and the
 * file's own $-variables ($fn = 50 at its top) hold in its modules and functions, and in
 * the children passed to them, over the caller's; its normal variables stay the file's.
 * Where every assignment is pure (pure_expr) and their first evaluation warned of nothing,
 * each call would compute the same values silently, so they are computed once and shared:
 * a call then gets that scope itself (*fresh false), or, if the file sets $-variables, a
 * new scope holding just those, over it. */
static Env *call_scope(Lang *L, Source *s, Env *e, bool *fresh)
{
    const Block *b = s->block;
    *fresh = true;
    if (s->top == TOP_UNKNOWN) {
        bool pure = true;
        for (size_t i = 0; pure && i < b->nassigns; i++)
            pure = pure_expr(b, b->assigns[i].expr);
        if (!pure) {
            s->top = TOP_IMPURE;
        } else {
            size_t diags = L->nwarnings + L->nerrors;
            Env *f = eval_top(L, b, L->builtins);
            if (L->nwarnings + L->nerrors != diags) {  /* this call's own scope, after all */
                s->top = TOP_IMPURE;
                env_release(L, f->dyn);
                f->dyn = env_retain(e);
                env_set_dskip(f);
                return f;
            }
            s->top = TOP_PURE;
            s->env = f;  /* owned by the source; released at the end of the run */
        }
    }
    if (s->top == TOP_IMPURE)
        return eval_top(L, b, e);
    Env *x = NULL;
    for (size_t i = 0; i < s->env->count; i++) {
        const Binding *v = &s->env->vars[i];
        if (!v->name->dollar)
            continue;
        if (!x)
            x = env_new(L, s->env, e, NULL);
        env_set(L, x, v->name, val_retain(v->v));
    }
    *fresh = x != NULL;
    return x ? x : s->env;
}

/* Searches the lexical chain; at a file's top level, then the files it `use`s, the last
 * use first.  use is not transitive: only a used file's own definitions are visible.  A
 * definition found in a used file gets a new scope for the call (call_scope). */
const FuncDef *env_find_func(Lang *L, Env *e, const Atom *name, Env **def_env,
                             bool *fresh)
{
    *fresh = false;
    for (Env *s = e; s; s = s->parent) {
        const FuncDef *f = func_in(s->block, name);
        if (f) {
            *def_env = s;
            return f;
        }
        for (size_t u = s->file && s->block ? s->block->nuses : 0; u-- > 0;) {
            Source *src = used_source(L, &s->block->uses[u]);
            if (src && (f = func_in(src->block, name))) {
                *def_env = call_scope(L, src, e, fresh);
                return f;
            }
        }
    }
    return NULL;
}

const ModDef *env_find_module(Lang *L, Env *e, const Atom *name, Env **def_env,
                              bool *fresh)
{
    *fresh = false;
    for (Env *s = e; s; s = s->parent) {
        const ModDef *m = module_in(s->block, name);
        if (m) {
            *def_env = s;
            return m;
        }
        for (size_t u = s->file && s->block ? s->block->nuses : 0; u-- > 0;) {
            Source *src = used_source(L, &s->block->uses[u]);
            if (src && (m = module_in(src->block, name))) {
                *def_env = call_scope(L, src, e, fresh);
                return m;
            }
        }
    }
    return NULL;
}

/* A used file, read and parsed once, on first use; NULL if it cannot be read (or while it is
 * being parsed: a use cycle finds nothing).  Nothing of it runs here: its assignments run
 * for the calls into it (call_scope). */
static Source *used_source(Lang *L, const UseRef *u)
{
    for (size_t i = 0; i < L->nsources; i++) {
        Source *s = L->sources[i];
        if (s->used && strcmp(s->path, u->path) == 0)
            return s->block ? s : NULL;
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
    Block *b = parse_file(L, f);
    L->evaluating = was;
    if (L->nerrors) {
        /* a syntax error in a library stops the run, as in the main file; the errors are
           already reported, so only the place of the use is added */
        diag_at(L, LANG_NOTE, u->span, "used from here");
        longjmp(*L->bail, 1);
    }
    s->block = b;
    return s;
}
