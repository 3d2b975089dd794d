/* exec.c - statements -> scene nodes: scopes, module instantiation (user modules with
 * children() and $children), the control modules (for, intersection_for, if, let, echo,
 * assert) and the modifiers * ! # %.  Builtin geometry is in modules.c. */
#include "interp.h"

#include <math.h>
#include <string.h>

enum { FOR_MAX_ELEMENTS = 10000 };  /* OpenSCAD: a module for() range yields at most 9,999 */


void nodes_push(Lang *L, NodeList *l, CsgNode *n)
{
    if (l->count == l->cap) {
        size_t ncap = l->cap ? l->cap * 2 : 8;
        CsgNode **p = csg_mem_realloc(L->mem, l->items, l->cap * sizeof *p, ncap * sizeof *p);
        if (!p)
            lang_oom(L, (Span){0});
        l->items = p;
        l->cap = ncap;
    }
    l->items[l->count++] = n;
}

void nodes_fini(Lang *L, NodeList *l)
{
    csg_mem_free(L->mem, l->items, l->cap * sizeof *l->items);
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
    if (children && children->count) {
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

void exec_block(Lang *L, const Block *b, Env *env, NodeList *out)
{
    for (size_t i = 0; i < b->nassigns; i++) {
        const Assign *a = &b->assigns[i];
        env_set(L, env, a->name, eval_expr(L, a->expr, env));
    }
    for (size_t i = 0; i < b->ninsts; i++)
        exec_inst(L, b->insts[i], env, out);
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

static size_t module_depth(Env *env)
{
    size_t n = 0;
    for (Env *e = env; e; e = e->dyn)
        n += e->is_module;
    return n;
}

static void call_module(Lang *L, const Inst *in, const ModDef *m, Env *def, Env *env,
                        NodeList *out)
{
    char here;
    size_t used = (size_t)(L->stack_base > &here ? L->stack_base - &here
                                                 : &here - L->stack_base);
    if (L->depth >= L->max_depth || used > L->stack_budget)
        lang_raise(L, in->span, "Recursion detected calling module '%s'", in->name->name);
    CallArgs a;
    callargs_eval(L, &in->args, env, in->span, &a);
    Env *me = env_new(L, def, env, m->body);
    me->is_module = true;
    me->module_name = in->name;
    me->children = in->children;
    me->children_env = env_retain(env);
    Frame fr = {"module", in->name, in->span, L->frame};
    L->frame = &fr;
    L->depth++;
    bind_params(L, &m->params, &a, me, "module", in->name);
    callargs_fini(L, &a);
    env_set(L, me, L->a->children, val_num(in->children ? (double)in->children->ninsts : 0));
    env_set(L, me, L->a->parent_modules, val_num((double)module_depth(me)));
    NodeList local = {0};
    exec_block(L, m->body, me, &local);
    emit_group(L, &local, in->span, out);
    nodes_fini(L, &local);
    env_release(L, me);
    L->depth--;
    L->frame = fr.up;
}

/* children(), children(i), children([i, j]), children(range) */
static void exec_children_call(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    Env *m = env;
    while (m && !m->is_module)
        m = m->parent;
    if (!m)
        return;  /* outside a module: nothing, as OpenSCAD */
    const Block *cb = m->children;
    size_t n = cb ? cb->ninsts : 0;
    CallArgs a;
    callargs_eval(L, &in->args, env, in->span, &a);
    Env *ce = cb ? env_new(L, m->children_env, env, cb) : NULL;
    if (cb)
        for (size_t i = 0; i < cb->nassigns; i++)
            env_set(L, ce, cb->assigns[i].name, eval_expr(L, cb->assigns[i].expr, ce));
    NodeList local = {0};
    bool group = true;
    if (a.count == 0) {
        for (size_t i = 0; i < n; i++)
            exec_inst(L, cb->insts[i], ce, &local);
    } else {
        Value v = a.vals[0];
        size_t nidx = v.type == VAL_VEC ? v.u.v->count : 1;
        group = v.type != VAL_NUM;
        if (v.type == VAL_RANGE) {
            nidx = range_iterations(L, v.u.r, FOR_MAX_ELEMENTS, in->span);
        } else if (v.type != VAL_VEC && v.type != VAL_NUM) {
            warn(L, in->span, "Bad parameter type (%s) for children, only accept: empty, "
                 "number, vector, range.", val_type_name(v.type));
            nidx = 0;
        }
        for (size_t k = 0; k < nidx; k++) {
            Value iv = v.type == VAL_VEC ? v.u.v->items[k]
                       : v.type == VAL_RANGE ? val_num(v.u.r->begin + (double)k * v.u.r->step)
                       : v;
            if (iv.type != VAL_NUM) {
                warn(L, in->span, "Bad parameter type (%s) for children, only accept: empty, "
                     "number, vector, range.", val_type_name(iv.type));
                continue;
            }
            double d = iv.u.n;
            if (!(d >= 0 && d < (double)n)) {
                char t[40];
                warn(L, in->span, "Children index (%s) out of bounds (%zu children)",
                     lang_format_number(d, t), n);
                continue;
            }
            exec_inst(L, cb->insts[(size_t)d], ce, &local);
        }
    }
    callargs_fini(L, &a);
    if (group)
        emit_group(L, &local, in->span, out);
    else
        for (size_t i = 0; i < local.count; i++)
            nodes_push(L, out, local.items[i]);
    nodes_fini(L, &local);
    env_release(L, ce);
}

/* ---- for and intersection_for ---------------------------------------------------------- */

typedef struct LoopCtx {
    const Inst *in;
    size_t level;
    Env *env;
    NodeList *out;       /* for: everything; intersection_for: one entry per iteration */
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
        if (!c->intersect) {
            exec_children(L, in->children, c->env, c->out);
            return;
        }
        NodeList one = {0};
        exec_children(L, in->children, c->env, &one);
        if (one.count == 1)
            nodes_push(L, c->out, one.items[0]);
        else
            emit_group(L, &one, in->span, c->out);
        nodes_fini(L, &one);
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

/* let()'s bindings: sequential; a name bound twice keeps its first value, with
 * OpenSCAD's warning (the expression form does the same in eval.c). */
static void let_bindings(Lang *L, const ArgList *args, Env *le)
{
    for (size_t i = 0; i < args->count; i++) {
        const Arg *g = &args->items[i];
        Value v = eval_expr(L, g->expr, le);
        bool dup = false;
        for (size_t k = 0; k < i && g->name; k++)
            dup |= args->items[k].name == g->name;
        if (dup) {
            Buf b;
            buf_init(&b, L);
            val_print(&b, v, true);
            warn(L, g->span, "Ignoring duplicate variable assignment %s = %s", g->name->name,
                 b.p);
            buf_fini(&b);
        }
        if (g->name && !dup)
            env_set(L, le, g->name, v);
        else
            val_release(L, v);
    }
}

static bool control_module(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    const Atoms *a = L->a;
    const Atom *n = in->name;
    if (n == a->for_ || n == a->intersection_for) {
        exec_for(L, in, env, out, n == a->intersection_for);
    } else if (n == a->children_mod) {
        exec_children_call(L, in, env, out);
    } else if (n == a->let) {
        Env *le = env_new(L, env, env, NULL);
        let_bindings(L, &in->args, le);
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
        if (in->children) {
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

static void exec_inst(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    if (in->modifiers & MOD_DISABLE)
        return;
    NodeList local = {0};
    if (in->kind == INST_IF) {
        Value c = eval_expr(L, in->cond, env);
        bool t = val_truthy(c);
        val_release(L, c);
        NodeList branch = {0};
        exec_children(L, t ? in->children : in->els, env, &branch);
        emit_group(L, &branch, in->span, &local);
        nodes_fini(L, &branch);
    } else {
        Env *def;
        const ModDef *m = env_find_module(L, env, in->name, &def);
        if (m)
            call_module(L, in, m, def, env, &local);
        else if (!control_module(L, in, env, &local) && !module_builtin(L, in, env, &local))
            warn(L, in->span, "Ignoring unknown module '%s'", in->name->name);
    }
    for (size_t i = 0; i < local.count; i++) {
        CsgNode *n = local.items[i];
        if (in->modifiers & MOD_HIGHLIGHT)
            n->flags |= CSG_FLAG_HIGHLIGHT;
        if (in->modifiers & MOD_BACKGROUND)
            n->flags |= CSG_FLAG_BACKGROUND;
        if (in->modifiers & MOD_ROOT) {
            if (L->roots_seen++)
                warn(L, in->span, "More than one Root Modifier (!)");
            else
                L->root_node = n;
        }
        nodes_push(L, out, n);
    }
    nodes_fini(L, &local);
}
