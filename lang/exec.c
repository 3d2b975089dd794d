/* exec.c - statements -> scene nodes: scopes, module instantiation (user modules with
 * children() and $children), the control modules (for, intersection_for, if, let, echo,
 * assert) and the modifiers * ! # %.  Builtin geometry is in modules.c. */
#include "interp.h"

#include <math.h>
#include <string.h>

enum { FOR_MAX_ELEMENTS = 10000 };  /* OpenSCAD: a module for() range yields at most 9,999 */


/* Node lists live in tracked memory: an error unwinding past a half-built list frees it. */
void nodes_push(Lang *L, NodeList *l, CsgNode *n)
{
    if (l->count == l->cap) {
        size_t ncap = l->cap ? l->cap * 2 : 8;
        CsgNode **p = tracked_alloc(L, ncap * sizeof *p);
        if (l->count)
            memcpy(p, l->items, l->count * sizeof *p);
        tracked_free(L, l->items);
        l->items = p;
        l->cap = ncap;
    }
    l->items[l->count++] = n;
}

void nodes_fini(Lang *L, NodeList *l)
{
    tracked_free(L, l->items);
    l->items = NULL;
    l->count = l->cap = 0;
}

CsgNode *node_make(Lang *L, CsgKind k, NodeList *children, Span sp)
{
    CsgScene *s = L->scene;
    if (s->primitives >= L->max_nodes && csg_kind_is_solid(k))
        lang_raise(L, sp, "the scene has more than %zu solids (raise the limit with "
                          "--max-nodes)", L->max_nodes);
    CsgNode *n = csg_node_new(s, k);
    if (!n)
        lang_oom(L, sp);
    n->line = sp.line;
    n->col = sp.col;
    n->file = sp.file;
    n->depth = 1;
    if (children && children->count) {
        for (size_t i = 0; i < children->count; i++)
            if (children->items[i]->depth >= n->depth)
                n->depth = children->items[i]->depth + 1;
        if (n->depth > CSG_MAX_DEPTH)
            lang_raise(L, sp, "solids and operations nested more than %d levels deep",
                       CSG_MAX_DEPTH);
        n->children = csg_arena_alloc(&s->arena, children->count * sizeof *n->children);
        if (!n->children)
            lang_oom(L, sp);
        memcpy(n->children, children->items, children->count * sizeof *n->children);
        n->count = children->count;
        children->count = 0;
    }
    return n;
}

static void exec_inst(Lang *L, const Inst *in, Env *env, NodeList *out);

/* ---- the root modifier -------------------------------------------------------------
 * Nodes made by a `!` instantiation are tagged while the tree is built; once the main
 * file is done, the root is chosen as OpenSCAD chooses it: depth first, a node before its
 * children, the first tagged node wins.  A second tagged node stops the search of its
 * level only (the enclosing levels go on), and the last such stop is the place OpenSCAD's
 * warning names. */

#define NODE_ROOT_TAG (1u << 31)  /* lang-private; cleared before the scene leaves lang */

static void find_root(CsgNode *const *kids, size_t n, CsgNode **root, CsgNode **next)
{
    for (size_t i = 0; i < n; i++) {
        CsgNode *v = kids[i];
        if (v->flags & NODE_ROOT_TAG) {
            if (*root) {
                *next = v;
                return;
            }
            *root = v;
        }
        find_root(v->children, v->count, root, next);
    }
}

static void clear_root_tags(CsgNode *const *kids, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        kids[i]->flags &= ~(unsigned)NODE_ROOT_TAG;
        clear_root_tags(kids[i]->children, kids[i]->count);
    }
}

/* Chooses the root among the main file's finished tree; the root drops its own # and %,
 * as OpenSCAD writes it. */
static void choose_root(Lang *L, const Block *b, const NodeList *top)
{
    CsgNode *root = NULL, *next = NULL;
    find_root(top->items, top->count, &root, &next);
    clear_root_tags(top->items, top->count);
    if (next) {
        Span sp = {0};
        sp.file = b->file;  /* a node keeps only its line: the main file's is assumed */
        sp.line = next->line;
        sp.col = 1;
        warn(L, sp, "More than one Root Modifier (!)");
    }
    if (root) {
        root->flags &= ~(unsigned)(CSG_FLAG_HIGHLIGHT | CSG_FLAG_BACKGROUND);
        L->root_node = root;
    }
}

void exec_block(Lang *L, const Block *b, Env *env, NodeList *out)
{
    for (size_t i = 0; i < b->nassigns; i++) {
        const Assign *a = &b->assigns[i];
        L->here = a->expr->span;
        env_set(L, env, a->name, eval_expr(L, a->expr, env));
    }
    for (size_t i = 0; i < b->ninsts; i++) {
        L->here = b->insts[i]->span;
        exec_inst(L, b->insts[i], env, out);
    }
    if (env->file && env->parent == L->builtins && L->roots_seen)  /* the main file */
        choose_root(L, b, out);
}

void exec_children(Lang *L, const Block *b, Env *env, NodeList *out)
{
    if (!b)
        return;
    Env *ce = env_new(L, env, env, b);
    exec_block(L, b, ce, out);
    env_release(L, ce);
}

/* Wraps what a statement produced into one group node appended to out. */
static void emit_group(Lang *L, NodeList *local, Span sp, NodeList *out)
{
    nodes_push(L, out, node_make(L, CSG_GROUP, local, sp));
}

/* ---- user modules and children() ------------------------------------------------------- */

/* A call's children are its instantiations that are not disabled: OpenSCAD drops `*`
 * ones before counting ($children) and indexing (children(i)). */
static size_t child_count(const Block *cb)
{
    size_t n = 0;
    for (size_t i = 0; cb && i < cb->ninsts; i++)
        n += !(cb->insts[i]->modifiers & MOD_DISABLE);
    return n;
}

static const Inst *nth_child(const Block *cb, size_t k)
{
    for (size_t i = 0; i < cb->ninsts; i++)
        if (!(cb->insts[i]->modifiers & MOD_DISABLE) && k-- == 0)
            return cb->insts[i];
    return NULL;
}

/* $parent_modules of a new module scope: one more than the nearest module scope along
 * the caller's dynamic chain records, so deep recursion does not walk the whole chain. */
static size_t module_depth(const Lang *L, Env *caller)
{
    for (Env *e = caller; e; e = e->dyn) {
        if (!e->is_module)
            continue;
        for (size_t i = 0; i < e->count; i++)
            if (e->vars[i].name == L->a->parent_modules && e->vars[i].v.type == VAL_NUM)
                return (size_t)e->vars[i].v.u.n + 1;
        return 1;
    }
    return 1;
}

/* Runs module m, defined in scope def (fresh: a used file's new scope for this call, owned
 * here and the dynamic parent of the module's scope), called by in from env. */
static void call_module(Lang *L, const Inst *in, const ModDef *m, Env *def, bool fresh,
                        Env *env, NodeList *out)
{
    char here;
    size_t used = (size_t)(L->stack_base > &here ? L->stack_base - &here
                                                 : &here - L->stack_base);
    if (L->depth >= L->max_depth || used > L->stack_budget)
        lang_raise(L, in->span, "Recursion detected calling module '%s'", in->name->name);
    /* the child block's assignments run once, here, before the arguments and in the
       caller's scope, as OpenSCAD runs them; children() then sees their values */
    Env *ce = env_retain(env);
    const Block *cb = in->children;
    if (cb && cb->nassigns) {
        env_release(L, ce);
        ce = env_new(L, env, env, cb);
        for (size_t i = 0; i < cb->nassigns; i++) {
            L->here = cb->assigns[i].expr->span;
            env_set(L, ce, cb->assigns[i].name, eval_expr(L, cb->assigns[i].expr, ce));
        }
    }
    CallArgs a;
    callargs_eval(L, &in->args, env, in->span, &a);
    Env *me = env_new(L, def, fresh ? def : env, m->body);
    if (fresh)
        env_release(L, def);  /* me holds it now */
    me->is_module = true;
    me->module_name = in->name;
    me->children = in->children;
    me->children_env = ce;
    L->depth++;
    bind_params(L, &m->params, &a, me, "module", in->name);
    callargs_fini(L, &a);
    for (size_t i = 0; i < m->nliteral_params; i++)
        warn(L, m->span, "Module %s: Parameter %s is overwritten with a literal", m->name->name,
             m->literal_params[i]->name);
    /* unless a parameter or an argument gave them, as OpenSCAD keeps those */
    if (!env_local(me, L->a->children))
        env_set(L, me, L->a->children, val_num((double)child_count(in->children)));
    if (!env_local(me, L->a->parent_modules))
        env_set(L, me, L->a->parent_modules, val_num((double)module_depth(L, env)));
    NodeList local = {0};
    exec_block(L, m->body, me, &local);
    emit_group(L, &local, in->span, out);
    nodes_fini(L, &local);
    env_release(L, me);
    L->depth--;
}

/* The text of v for a message: as echo prints it, or as str() does. */
static void value_text(Lang *L, Value v, bool quote, char *out, size_t n)
{
    Buf b;
    buf_init(&b, L);
    val_print(&b, v, quote);
    snprintf(out, n, "%s", b.p ? b.p : "");
    buf_fini(&b);
}

/* A child index as OpenSCAD converts it: to an int, INT_MIN when it does not fit. */
static int32_t child_index(double d)
{
    return d > -2147483649.0 && d < 2147483648.0 ? (int32_t)d : INT32_MIN;
}

/* What children() selects from the call's child block. */
typedef struct ChildSel {
    const Block *cb;     /* the call's child block (NULL: none) */
    Env *ce;             /* its scope */
    NodeList *out;
} ChildSel;

/* Instantiates child d, or warns as OpenSCAD does (these warnings carry no place). */
static void child_at(Lang *L, ChildSel *s, double d)
{
    int32_t i = child_index(d);
    size_t n = child_count(s->cb);
    if (i < 0)
        warn(L, (Span){0}, "Negative children index (%d) not allowed", (int)i);
    else if ((size_t)i >= n)
        warn(L, (Span){0}, "Children index (%d) out of bounds (%zu children)", (int)i, n);
    else
        exec_inst(L, nth_child(s->cb, (size_t)i), s->ce, s->out);
}

/* children([i, j, ...]): each element a number, others warned about and passed over. */
static void children_vector(Lang *L, ChildSel *s, const Vec *v)
{
    for (size_t k = 0; k < v->count; k++) {
        if (v->items[k].type == VAL_NUM) {
            child_at(L, s, v->items[k].u.n);
            continue;
        }
        char t[200];
        value_text(L, v->items[k], false, t, sizeof t);
        warn(L, (Span){0}, "Bad parameter type (%s) for children, only accept: empty, number, "
             "vector, range.", t);
    }
}

/* children([b:s:e]); false (nothing made) when the range is too long. */
static bool children_range(Lang *L, ChildSel *s, const Range *r, Span sp)
{
    size_t n = range_count(r);
    if (n == SIZE_MAX || n >= FOR_MAX_ELEMENTS) {
        warn(L, sp, "Bad range parameter for children: too many elements (%zu)",
             n == SIZE_MAX ? (size_t)UINT32_MAX : n);
        return false;
    }
    for (size_t i = 0; i < n; i++)
        child_at(L, s, i ? r->begin + (double)i * r->step : r->begin);
    return true;
}

/* The scope module scope m's child block runs in from env: the block's assignments (run at
 * the call, call_module) bound in it again, so the children see them as the block's own,
 * $-variables included. */
static Env *child_scope(Lang *L, Env *m, Env *env)
{
    const Block *cb = m->children;
    Env *ce = env_new(L, m->children_env, env, cb);
    for (size_t i = 0; i < cb->nassigns; i++) {
        Binding *b = env_local(m->children_env, cb->assigns[i].name);
        if (b)
            env_set(L, ce, cb->assigns[i].name, val_retain(b->v));
    }
    return ce;
}

/* children(), children(i), children([i, j]), children(range).  A single index gives the
 * child itself; the other forms a group, as OpenSCAD's tree shows; a bad argument gives
 * nothing.  Only the first argument counts, whatever its name.  Returns false when the
 * nodes made are the children's own (the call's modifiers do not apply to them). */
static bool exec_children_call(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    Env *m = env;
    while (m && !m->is_module)
        m = m->parent;
    if (!m)
        return true;  /* outside a module: nothing, as OpenSCAD */
    const Block *cb = m->children;
    CallArgs a;
    callargs_eval(L, &in->args, env, in->span, &a);
    Env *ce = cb ? child_scope(L, m, env) : NULL;
    NodeList local = {0};
    ChildSel sel = {cb, ce, &local};
    Value v = a.count ? a.vals[0] : val_undef();
    bool group = true;
    if (a.count == 0) {
        for (size_t i = 0; cb && i < cb->ninsts; i++)
            exec_inst(L, cb->insts[i], ce, &local);
    } else if (v.type == VAL_NUM) {
        child_at(L, &sel, v.u.n);
        group = false;
    } else if (v.type == VAL_VEC) {
        children_vector(L, &sel, v.u.v);
    } else if (v.type == VAL_RANGE) {
        group = children_range(L, &sel, v.u.r, in->span);
    } else {
        char t[200];
        value_text(L, v, true, t, sizeof t);
        warn(L, in->span, "Bad parameter type (%s) for children, only accept: empty, number, "
             "vector, range", t);
        group = false;
    }
    callargs_fini(L, &a);
    if (group)
        emit_group(L, &local, in->span, out);
    else
        for (size_t i = 0; i < local.count; i++)
            nodes_push(L, out, local.items[i]);
    nodes_fini(L, &local);
    env_release(L, ce);
    return group;
}

/* The nodes of the enclosing module's children (all of them when index < 0, else child
 * index), for the geometry queries; false outside a module. */
bool children_nodes(Lang *L, Env *env, double index, NodeList *out)
{
    Env *m = env;
    while (m && !m->is_module)
        m = m->parent;
    if (!m)
        return false;
    const Block *cb = m->children;
    if (!cb)
        return true;
    Env *ce = child_scope(L, m, env);
    ChildSel sel = {cb, ce, out};
    if (index < 0)
        for (size_t i = 0; i < cb->ninsts; i++)
            exec_inst(L, cb->insts[i], ce, out);
    else
        child_at(L, &sel, index);
    env_release(L, ce);
    return true;
}

/* ---- for and intersection_for ---------------------------------------------------------- */

typedef struct LoopCtx {
    const Inst *in;
    size_t level;
    Env *env;
    NodeList *out;       /* every iteration's nodes, flattened (intersection_for too) */
    bool intersect;
} LoopCtx;

static void loop_level(Lang *L, LoopCtx *c);

static void loop_item(Lang *L, Value item, void *vctx)
{
    LoopCtx *c = vctx;
    const Arg *a = &c->in->args.items[c->level];
    Env *it = env_new(L, c->env, c->env, NULL);
    if (a->name)
        env_set(L, it, a->name, val_retain(item));
    LoopCtx next = *c;
    next.level++;
    next.env = it;
    loop_level(L, &next);
    env_release(L, it);
}

static void loop_level(Lang *L, LoopCtx *c)
{
    const Inst *in = c->in;
    if (c->level == in->args.count) {
        exec_children(L, in->children, c->env, c->out);
        return;
    }
    const Arg *a = &in->args.items[c->level];
    Value v = eval_expr(L, a->expr, c->env);
    iterate_value(L, v, FOR_MAX_ELEMENTS, a->expr->span, loop_item, c);
    val_release(L, v);
}

static void exec_for(Lang *L, const Inst *in, Env *env, NodeList *out, bool intersect)
{
    NodeList local = {0};
    LoopCtx c = {in, 0, env, &local, intersect};
    if (in->args.count)
        loop_level(L, &c);
    CsgNode *n = node_make(L, intersect ? CSG_INTERSECTION : CSG_GROUP, &local, in->span);
    nodes_push(L, out, n);
    nodes_fini(L, &local);
}

/* ---- the instantiation switch ---------------------------------------------------------- */

static bool control_module(Lang *L, const Inst *in, Env *env, NodeList *out, bool *own)
{
    const Atoms *a = L->a;
    const Atom *n = in->name;
    if (n == a->for_ || n == a->intersection_for) {
        exec_for(L, in, env, out, n == a->intersection_for);
    } else if (n == a->children_mod || n == a->child) {
        if (n == a->child)  /* deprecated, as OpenSCAD 2021.01 says once, with no place */
            diag_at(L, LANG_DEPRECATED, (Span){0},
                    "child() will be removed in future releases. Use children() instead.");
        *own = exec_children_call(L, in, env, out);
    } else if (n == a->let || n == a->assign) {
        Env *le = env_new(L, env, env, NULL);
        if (n == a->let) {
            bind_let(L, &in->args, le);
        } else {  /* deprecated assign(): each named value from the enclosing scope */
            diag_at(L, LANG_DEPRECATED, in->span, "The assign() module will be removed in "
                    "future releases. Use a regular assignment instead.");
            for (size_t i = 0; i < in->args.count; i++)
                if (in->args.items[i].name)
                    env_set(L, le, in->args.items[i].name,
                            eval_expr(L, in->args.items[i].expr, env));
        }
        NodeList local = {0};
        exec_children(L, in->children, le, &local);
        emit_group(L, &local, in->span, out);
        nodes_fini(L, &local);
        env_release(L, le);
    } else if (n == a->echo || n == a->assert_) {
        if (n == a->echo)
            exec_echo(L, &in->args, env, in->span);
        else
            exec_assert(L, &in->args, env, in->span);
        if (in->children && in->children->ninsts) {  /* echo() {} makes no node */
            NodeList local = {0};
            exec_children(L, in->children, env, &local);
            emit_group(L, &local, in->span, out);
            nodes_fini(L, &local);
        }
    } else {
        return false;
    }
    return true;
}

/* The name an instantiation has in a trace: the module's, or "if". */
static const Atom *inst_name(Lang *L, const Inst *in)
{
    if (in->kind == INST_CALL)
        return in->name;
    const Atom *a = atom_intern(&L->atoms, "if", 2);
    if (!a)
        lang_oom(L, in->span);
    return a;
}

/* Runs one instantiation.  Every one, builtin or not, is a frame of the call trace, as
 * OpenSCAD's traces name them ("called by 'translate'"). */
static void exec_inst(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    if (in->modifiers & MOD_DISABLE)
        return;
    Frame fr = {"module", inst_name(L, in), in->span, L->frame};
    L->frame = &fr;
    NodeList local = {0};
    bool own = true;  /* false: the nodes are another instantiation's (children(i)) */
    if (in->kind == INST_IF) {
        Value c = eval_expr(L, in->cond, env);
        bool t = val_truthy(c);
        val_release(L, c);
        if (t || in->els) {  /* a false if without else makes no node */
            NodeList branch = {0};
            exec_children(L, t ? in->children : in->els, env, &branch);
            emit_group(L, &branch, in->span, &local);
            nodes_fini(L, &branch);
        }
    } else {
        Env *def;
        bool fresh;
        const ModDef *m = env_find_module(L, env, in->name, &def, &fresh);
        if (m)
            call_module(L, in, m, def, fresh, env, &local);
        else if (!control_module(L, in, env, &local, &own) &&
                 !module_builtin(L, in, env, &local))
            warn(L, in->span, "Ignoring unknown module '%s'", in->name->name);
    }
    for (size_t i = 0; i < local.count; i++) {
        CsgNode *n = local.items[i];
        unsigned mods = own ? in->modifiers : 0;
        bool root = mods & MOD_ROOT;
        if (mods & MOD_HIGHLIGHT)
            n->flags |= CSG_FLAG_HIGHLIGHT;
        if (mods & MOD_BACKGROUND)
            n->flags |= CSG_FLAG_BACKGROUND;
        if (root) {  /* the root is chosen when the whole tree is built */
            n->flags |= NODE_ROOT_TAG;
            L->roots_seen++;
        }
        nodes_push(L, out, n);
    }
    nodes_fini(L, &local);
    L->frame = fr.up;
}
