/* worldray.c - ray queries on the compiled world (world.c builds it): the ray-interval CSG
 * evaluation with box pruning and early outs, the point-inside query, the first hit (one
 * ray, and four in lanes) and the shadow tests, with POV-Ray's union of the top level. */
#include "kernel.h"
#include "mesh.h"

#include <math.h>
#include <string.h>

/* ---- ray queries ------------------------------------------------------------------------- */

void csg_scratch_init(CsgScratch *s, CsgMem *mem)
{
    s->mem = mem;
    s->buf = NULL;
    s->top = s->cap = 0;
    s->failed = false;
}

void csg_scratch_fini(CsgScratch *s)
{
    csg_mem_free(s->mem, s->buf, s->cap * sizeof *s->buf);
    s->buf = NULL;
    s->top = s->cap = 0;
}

int scratch_grow(CsgScratch *s, size_t need)
{
    size_t ncap = s->cap ? s->cap : 256;
    while (ncap < need)
        ncap *= 2;
    CsgInterval *b = csg_mem_realloc(s->mem, s->buf, s->cap * sizeof *b, ncap * sizeof *b);
    if (!b)
        return -1;
    s->buf = b;
    s->cap = ncap;
    return 0;
}

/* Room for n more intervals at the top of the scratch; -1 when out of memory. */
static inline int reserve(CsgScratch *s, size_t n)
{
    return scratch_room(s, s->top + n);
}

typedef struct List { size_t off, count; } List;

static CsgSpans view(const CsgScratch *s, List l)
{
    CsgSpans v = {l.count, s->buf + l.off};
    return v;
}

static int eval(const WNode *n, const KRay *r, CsgScratch *s, CsgStats *st, List *out);

/* Keeps the n intervals at iv that reach into the query's window; returns how many. */
static size_t windowed(const KRay *r, CsgInterval *iv, int n)
{
    size_t m = 0;
    double wlo = r->wlo, whi = r->whi;
    for (int i = 0; i < n; i++)
        if (iv[i].out.t >= wlo && iv[i].in.t <= whi) {
            if (m != (size_t)i)  /* mostly every interval is kept: no copy onto itself */
                iv[m] = iv[i];
            m++;
        }
    return m;
}

/* acc op= k, where k lies right after acc at the top of the scratch and acc starts at base. */
static int combine(CsgScratch *s, WNodeKind kind, size_t base, List *acc, List k)
{
    if (k.count == 0) {
        if (kind == WN_INTERSECTION)
            acc->count = 0;
        s->top = acc->off + acc->count;
        return 0;
    }
    if (reserve(s, acc->count + k.count + 1))
        return -1;
    CsgSpans a = view(s, *acc), b = view(s, k);
    CsgInterval *res = s->buf + s->top;
    size_t m = kind == WN_UNION ? spans_union(&a, &b, res)
               : kind == WN_INTERSECTION ? spans_intersection(&a, &b, res)
               : spans_difference(&a, &b, res);
    for (size_t i = 0; i < m; i++)  /* down to base: forward, as the lists are short */
        s->buf[base + i] = res[i];
    acc->off = base;
    acc->count = m;
    s->top = base + m;
    return 0;
}

/* A walk pushes at most three children per wide level; wide trees are at most about 40
 * levels deep (bvh.c's SAH_DEPTH binary levels, then medians, at least one binary level per
 * wide level and usually two). */
enum { BVH_STACK = 256 };

/* Item j of BVH union n into a list at the top of the scratch: a sphere from the BVH's own
 * copy of its numbers (the kid is only touched on a hit), any other kid evaluated. */
static int eval_item(const WNode *n, uint32_t j, const KRay *r, CsgScratch *s, CsgStats *st,
                     List *out)
{
    const BvhSphere *q = &n->bvh->sph[j];
    if (!(q->r2 == q->r2))
        return eval(n->kids[n->bvh->items[j]], r, s, st, out);
    st->prim_tests++;
    out->off = s->top;
    out->count = 0;
    double t0, t1;
    if (!sphere_roots(q->c, q->r2, r, &t0, &t1))
        return 0;
    if (reserve(s, 1))
        return -1;
    const CsgPrim *p = n->kids[n->bvh->items[j]]->prim;
    s->buf[s->top].in = (CsgEnd){t0, p, 0, 0, 0};
    s->buf[s->top].out = (CsgEnd){t1, p, 0, 0, 0};
    s->top++;
    out->count = 1;
    return 0;
}

/* Calls visit on every kid of a BVH union whose box the ray may cross within (tmin, tmax):
 * the unbounded kids (kid given), then the tree's items in no particular order (kid NULL,
 * j the item).  A non-zero return from visit stops the walk and is returned. */
typedef int (*KidFn)(const WNode *n, const WNode *kid, uint32_t j, void *ctx);
static int bvh_walk(const WNode *n, const KRay *r, double tmin, double tmax, CsgStats *st,
                    KidFn visit, void *ctx)
{
    const Bvh *bvh = n->bvh;
    int rc;
    for (uint32_t i = 0; i < bvh->nloose; i++)
        if ((rc = visit(n, n->kids[bvh->loose[i]], 0, ctx)))
            return rc;
    uint32_t stack[BVH_STACK];
    int top = 0;
    if (bvh->nwide)
        stack[top++] = 0;
    Bvh4Ray w = bvh4_ray(r);
    while (top > 0) {
        const Bvh4Node *b = &bvh->wide[stack[--top]];
        double t0[4];
        st->box_tests += b->n;
        for (unsigned m = bvh4_hit(b, &w, tmin, tmax, t0); m; m &= m - 1) {
            int k = __builtin_ctz(m);
            uint32_t first = bvh4_index(b->ref[k]), cnt = bvh4_count(b->ref[k]);
            if (!cnt) {
                stack[top++] = first;
                continue;
            }
            for (uint32_t i = first; i < first + cnt; i++)
                if ((rc = visit(n, NULL, i, ctx)))
                    return rc;
        }
    }
    return 0;
}

typedef struct UnionCtx {
    const KRay *r;
    CsgScratch *s;
    CsgStats *st;
    size_t base;
    List *acc;
} UnionCtx;

static int union_kid(const WNode *n, const WNode *kid, uint32_t j, void *vctx)
{
    UnionCtx *c = vctx;
    List k;
    int rc = kid ? eval(kid, c->r, c->s, c->st, &k) : eval_item(n, j, c->r, c->s, c->st, &k);
    return rc || combine(c->s, WN_UNION, c->base, c->acc, k) ? -1 : 0;
}

/* A large union: only the kids whose boxes the ray crosses, found through the BVH. */
static int eval_bvh(const WNode *n, const KRay *r, CsgScratch *s, CsgStats *st, List *acc)
{
    acc->off = s->top;
    acc->count = 0;
    UnionCtx c = {r, s, st, s->top, acc};
    return bvh_walk(n, r, -CSG_INF, CSG_INF, st, union_kid, &c);
}

/* A flat operation (mark_flat) into out (room for FLAT_SPANS + 1): the kids' lists live
 * on the stack, primitives are queried directly and the running result alternates between
 * two buffers.  The same lists, statistics and early outs as the general path of eval_in. */
static size_t flat_spans(const WNode *n, const KRay *r, CsgStats *st, CsgInterval *out);

/* Kid k of a flat operation: a primitive's intervals, or a flat operation's after its box. */
static size_t flat_kid(const WNode *k, const KRay *r, CsgStats *st, CsgInterval *out)
{
    if (k->kind == WN_PRIM)
        return windowed(r, out, prim_query_inline(k->prim, r, st, out));
    st->box_tests++;
    double t0, t1;
    if (!box_hit(&k->box, r, &t0, &t1) || t1 < r->wlo || t0 > r->whi)
        return 0;
    st->csg_evals++;
    return flat_spans(k, r, st, out);
}

static size_t flat_spans(const WNode *n, const KRay *r, CsgStats *st, CsgInterval *out)
{
    if (n->obb && r->axial && !prim_pov_object_bbox(n->obb, r))
        return 0;
    CsgInterval buf[2][FLAT_SPANS + 1];
    CsgInterval *acc = buf[0], *res = buf[1];
    size_t na = flat_kid(n->kids[0], r, st, acc);
    for (uint32_t i = 1; i < n->count; i++) {
        if (na == 0 && n->kind != WN_UNION)
            break;  /* nothing left to intersect with or subtract from */
        size_t nk = flat_kid(n->kids[i], r, st, out);
        if (nk == 0) {
            if (n->kind == WN_INTERSECTION)
                na = 0;
            continue;
        }
        CsgSpans a = {na, acc}, b = {nk, out};
        na = n->kind == WN_UNION ? spans_union(&a, &b, res)
             : n->kind == WN_INTERSECTION ? spans_intersection(&a, &b, res)
             : spans_difference(&a, &b, res);
        CsgInterval *t = acc;
        acc = res;
        res = t;
    }
    for (size_t i = 0; i < na; i++)  /* a few intervals: no call to memcpy */
        out[i] = acc[i];
    return na;
}

/* A flat operation's list onto the top of the scratch. */
static int eval_flat(const WNode *n, const KRay *r, CsgScratch *s, CsgStats *st, List *out)
{
    out->off = s->top;
    out->count = 0;
    if (reserve(s, FLAT_SPANS + 1))
        return -1;
    out->count = flat_spans(n, r, st, s->buf + s->top);
    s->top += out->count;
    return 0;
}

/* Evaluates n, whose box r crosses over [t0, t1], into a list at the top of the scratch;
 * -1 when out of memory. */
static int eval_in(const WNode *n, const KRay *r, double t0, double t1, CsgScratch *s,
                   CsgStats *st, List *out)
{
    out->off = s->top;
    out->count = 0;
    if (n->kind == WN_PRIM) {
        st->prim_tests++;  /* the box is known crossed: no second box test */
        if (reserve(s, 2))
            return -1;
        CsgInterval *iv = s->buf + s->top;
        out->count = windowed(r, iv, prim_spans(n->prim, r, t0, t1, iv));
        s->top += out->count;
        return 0;
    }
    if (n->kind == WN_MESH)
        return mesh_spans(n->prim, r, s, st, &out->count);
    st->csg_evals++;
    if (n->obb && r->axial && !prim_pov_object_bbox(n->obb, r))
        return 0;
    if (n->bvh)
        return eval_bvh(n, r, s, st, out);
    if (n->flat)
        return eval_flat(n, r, s, st, out);
    size_t base = s->top;
    List acc;
    if (eval(n->kids[0], r, s, st, &acc))
        return -1;
    for (uint32_t i = 1; i < n->count; i++) {
        if (acc.count == 0 && n->kind != WN_UNION)
            break;  /* nothing left to intersect with or subtract from */
        List k;
        if (eval(n->kids[i], r, s, st, &k) || combine(s, n->kind, base, &acc, k))
            return -1;
    }
    *out = acc;
    s->top = acc.off + acc.count;
    return 0;
}

/* A primitive's intervals onto the top of the scratch (its box tested where that helps). */
static int eval_prim(const CsgPrim *p, const KRay *r, CsgScratch *s, CsgStats *st, List *out)
{
    out->off = s->top;
    if (reserve(s, 2))
        return -1;
    CsgInterval *iv = s->buf + s->top;
    out->count = windowed(r, iv, prim_query_inline(p, r, st, iv));
    s->top += out->count;
    return 0;
}

/* As eval_in, after testing n's box (a miss gives an empty list). */
static int eval(const WNode *n, const KRay *r, CsgScratch *s, CsgStats *st, List *out)
{
    if (n->kind == WN_PRIM)
        return eval_prim(n->prim, r, s, st, out);
    out->off = s->top;
    out->count = 0;
    st->box_tests++;
    double t0, t1;
    if (!box_hit(&n->box, r, &t0, &t1) || t1 < r->wlo || t0 > r->whi)
        return 0;
    return eval_in(n, r, t0, t1, s, st, out);
}

int csg_world_spans(const CsgWorld *w, const CsgRay *ray, CsgScratch *s, CsgStats *st,
                    CsgSpans *out)
{
    KRay kr;
    kray_init(&kr, ray);
    const KRay *r = &kr;
    CsgStats dummy;
    if (!st)
        st = &dummy;
    st->rays++;
    s->top = 0;
    out->count = 0;
    out->items = NULL;
    if (!w->root)
        return 0;
    List l;
    if (eval(w->root, r, s, st, &l)) {
        s->failed = true;
        return -1;
    }
    *out = view(s, l);
    return 0;
}

static bool inside(const WNode *n, const double p[3])
{
    for (int i = 0; i < 3; i++)
        if (p[i] < n->box.lo[i] || p[i] > n->box.hi[i])
            return false;
    switch (n->kind) {
    case WN_PRIM:
        return prim_inside(n->prim, p);
    case WN_MESH:
        return mesh_inside(n->prim->mesh, p);
    case WN_UNION:
        for (uint32_t i = 0; i < n->count; i++)
            if (inside(n->kids[i], p))
                return true;
        return false;
    case WN_INTERSECTION:
        for (uint32_t i = 0; i < n->count; i++)
            if (!inside(n->kids[i], p))
                return false;
        return true;
    case WN_DIFFERENCE:
        if (!inside(n->kids[0], p))
            return false;
        for (uint32_t i = 1; i < n->count; i++)
            if (inside(n->kids[i], p))
                return false;
        return true;
    }
    return false;
}

bool csg_world_inside(const CsgWorld *w, const double p[3])
{
    return w->root && inside(w->root, p);
}

/* Is p inside a kid of a union at or below n whose box meets a sibling's?  (With top, n is
 * the top level, whose own kids are POV-Ray's union already.) */
static bool nested_overlap(const WNode *n, const double p[3], bool top)
{
    for (uint32_t i = 0; n->kind != WN_PRIM && n->kind != WN_MESH && i < n->count; i++) {
        const WNode *k = n->kids[i];
        if (!top && n->kind == WN_UNION && inside(k, p))
            for (uint32_t j = 0; j < n->count; j++) {
                CsgBox b = k->box;
                box_clip(&b, &n->kids[j]->box);
                if (j != i && !box_is_empty(&b))
                    return true;
            }
        if (nested_overlap(k, p, false))
            return true;
    }
    return false;
}

bool csg_world_inside_nested_overlap(const CsgWorld *w, const double p[3])
{
    const WNode *r = w->root;
    return r && nested_overlap(r, p, r->kind == WN_UNION);
}

bool csg_world_enclosed(const CsgWorld *w, const double p[3])
{
    return w->view_root && inside(w->view_root, p);  /* the solids not kept apart */
}

bool csg_end_visible(const CsgEnd *e)
{
    return e->prim && !(e->prim->invisible & (1u << e->surface));
}

const CsgMaterial *csg_end_material(const CsgEnd *e)
{
    return e->prim ? e->prim->material : NULL;
}

uint32_t csg_end_object(const CsgEnd *e)
{
    return e->prim ? e->prim->id + 1 : 0;
}

/* The first visible end of a list with tmin < t < tmax, or NULL. */
static const CsgEnd *first_visible(CsgSpans sp, double tmin, double tmax)
{
    for (size_t i = 0; i < sp.count; i++) {
        const CsgInterval *iv = &sp.items[i];
        if (iv->in.t >= tmax)
            break;
        if (iv->in.t > tmin && csg_end_visible(&iv->in))
            return &iv->in;
        if (iv->out.t > tmin && iv->out.t < tmax && csg_end_visible(&iv->out))
            return &iv->out;
    }
    return NULL;
}

/* Could the first visible end e (NULL: none) of a union's merged list sp past tmin differ
 * from POV-Ray's union, the nearest visible end of any one kid?  Only where the merged list
 * is inside past tmin before e: a kid's own ends there (a face two touching kids share, a
 * kid inside another) are not ends of the merge.  Outside the merge no kid has an end, so
 * e is then an entry; the doubt is an exit (its interval began at or before tmin, or its
 * entry is a hidden surface), or no end while the ray starts inside. */
static bool merge_in_doubt(CsgSpans sp, const CsgEnd *e, double tmin)
{
    if (e)  /* an exit lies at an odd multiple of an end's size into its interval */
        return (size_t)((const char *)e - (const char *)sp.items) % sizeof(CsgInterval) != 0;
    for (size_t i = 0; i < sp.count; i++)
        if (sp.items[i].out.t > tmin)
            return sp.items[i].in.t <= tmin;
    return false;
}

/* A child waiting on the first hit's stack (ref as in Bvh4Node); t0 is where the ray enters
 * its box. */
typedef struct Pending { uint64_t ref; double t0; } Pending;

/* Child c of b onto the stack if the ray crosses it (bit c of m): the slot is written either
 * way and the stack grows only for a crossed child, so there is no branch on the outcome. */
static inline int push_child(Pending *stack, int top, const Bvh4Node *b, unsigned m,
                             const double t0[4], unsigned c)
{
    stack[top] = (Pending){b->ref[c], t0[c]};
    return top + (int)(m >> c & 1);
}

typedef struct ApartCtx {
    const KRay *r;
    CsgScratch *s;
    CsgStats *st;
    double tmin;
    CsgEnd *hit;
    double entry;  /* where the ray enters the bounds of the kid *hit is on */
    double cut;    /* the walk's limit: *hit's t (a kid whose box the ray enters after it
                      cannot have a nearer end, nor an equal one on bounds entered first) */
    bool got;
} ApartCtx;

/* Kid `kid` (or item j) of union n: its nearest visible end past tmin into c->hit if it
 * is nearer than the one so far, or as near and on a kid whose bounds the ray enters
 * first.  POV-Ray's bounding tree takes the objects in the order the ray enters their
 * bounds and keeps the first of equal hits: of two touching boxes, a ray from inside one
 * meets the face they share on that one (examples/chess.scad). */
static int apart_kid(const WNode *n, const WNode *kid, uint32_t j, void *vctx)
{
    ApartCtx *c = vctx;
    size_t top = c->s->top;
    List k;
    int rc = kid ? eval(kid, c->r, c->s, c->st, &k) : eval_item(n, j, c->r, c->s, c->st, &k);
    if (rc)
        return -1;
    const CsgEnd *e = first_visible(view(c->s, k), c->tmin, CSG_INF);
    if (e && (!c->got || e->t <= c->hit->t)) {
        double t0 = -CSG_INF, t1;
        const WNode *w = kid ? kid : n->kids[n->bvh->items[j]];
        if (box_finite(&w->box) && !box_hit(&w->box, c->r, &t0, &t1))
            t0 = CSG_INF;
        if (!c->got || e->t < c->hit->t || t0 < c->entry) {
            *c->hit = *e;
            c->entry = t0;
            c->cut = e->t;
            c->got = true;
        }
    }
    c->s->top = top;
    return 0;
}

/* apart_kid on every kid of BVH union u whose box the ray crosses within (tmin, c->cut),
 * nearest first: each node's crossed children pushed far first in the octant's near-first
 * order (as first_hit_walk pushes them), and one popped after the cut has passed its entry
 * dropped, so the walk ends soon after the nearest hit. */
static int apart_walk(const WNode *u, const KRay *r, double tmin, CsgStats *st, ApartCtx *c)
{
    const Bvh *bvh = u->bvh;
    for (uint32_t i = 0; i < bvh->nloose; i++)
        if (apart_kid(u, u->kids[bvh->loose[i]], 0, c))
            return -1;
    Pending stack[BVH_STACK];
    int top = 0;
    if (bvh->nwide)
        stack[top++] = (Pending){0, -CSG_INF};  /* the root */
    Bvh4Ray w = bvh4_ray(r);
    while (top > 0) {
        Pending p = stack[--top];
        if (p.t0 > c->cut)
            continue;
        if (bvh4_count(p.ref)) {
            for (uint32_t i = bvh4_index(p.ref); i < bvh4_index(p.ref) + bvh4_count(p.ref); i++)
                if (apart_kid(u, NULL, i, c))
                    return -1;
            continue;
        }
        const Bvh4Node *b = &bvh->wide[bvh4_index(p.ref)];
        double t0[4];
        st->box_tests += b->n;
        unsigned m = bvh4_hit(b, &w, tmin, c->cut, t0), ord = b->ord[w.oct];
        for (int e = 3; e >= 0; e--)
            top = push_child(stack, top, b, m, t0, ord >> (2 * e) & 3);
    }
    return 0;
}

/* The first hit of r past tmin on union u as POV-Ray's union sees it, each kid's surfaces
 * its own: the nearest visible end of any kid (of equal ones, apart_kid's).  For a ray
 * the merge is in doubt for (merge_in_doubt): one starting inside a solid of the top level,
 * which a reflected ray does when it enters a solid within the nearest accepted hit, or one
 * from an eye inside.  Out of line and cold: the walks that call it stay small.  Out of
 * memory marks s failed. */
__attribute__((noinline, cold))
static bool apart_first_hit(const WNode *u, const KRay *r, double tmin, CsgScratch *s,
                            CsgStats *st, CsgEnd *hit)
{
    ApartCtx c = {r, s, st, tmin, hit, CSG_INF, CSG_INF, false};
    s->top = 0;
    int rc = 0;
    if (u->bvh)
        rc = apart_walk(u, r, tmin, st, &c);
    else
        for (uint32_t i = 0; i < u->count && !rc; i++)
            rc = apart_kid(u, u->kids[i], 0, &c);
    if (rc)
        s->failed = true;
    return c.got;
}

/* Does the line of r cross box b within (tmin, tmax)?  The crossing goes to t0..t1. */
static inline bool box_window(const CsgBox *b, const KRay *r, double tmin, double tmax, double *t0,
                       double *t1)
{
    return box_hit(b, r, t0, t1) && *t1 >= tmin && *t0 <= tmax;
}


/* A sphere's interval [t0, t1] as a list at the top of the scratch; -1 when out of memory. */
static inline int sphere_list(CsgScratch *s, const CsgPrim *p, double t0, double t1, List *k)
{
    if (reserve(s, 1))
        return -1;
    s->buf[s->top].in = (CsgEnd){t0, p, 0, 0, 0};
    s->buf[s->top].out = (CsgEnd){t1, p, 0, 0, 0};
    *k = (List){s->top++, 1};
    return 0;
}

/* List k, right after acc at the top of the scratch, into the first hit's union acc, cut
 * lowered to the best visible end; -1 when out of memory. */
static inline int take(CsgScratch *s, List *acc, List k, double tmin, double *cut)
{
    if (combine(s, WN_UNION, 0, acc, k))
        return -1;
    const CsgEnd *best = first_visible(view(s, *acc), tmin, CSG_INF);
    if (best)
        *cut = best->t;
    return 0;
}

/* Leaf items first..first+count of BVH union n into the front-to-back union acc, lowering
 * cut to the best visible end so far; -1 when out of memory.  Inlined into each copy of the
 * walk (as it was into the one walk before there were two). */
KERNEL_INLINE int first_hit_leaf(const WNode *n, uint32_t first, uint32_t count,
                                 const KRay *r, double tmin, CsgScratch *s, CsgStats *st,
                                 List *acc, double *cut)
{
    const Bvh *bvh = n->bvh;
    for (uint32_t j = first; j < first + count; j++) {
        List k;
        const BvhSphere *q = &bvh->sph[j];
        if (q->r2 == q->r2) {
            /* a sphere, here without a call: most miss.  Its interval is dropped when it
             * ends before the window (as eval_prim's windowed does) or starts after the cut
             * (as a box entered after it is) */
            double t0, t1;
            st->prim_tests++;
            if (!sphere_roots(q->c, q->r2, r, &t0, &t1) || t1 < r->wlo || t0 > *cut)
                continue;
            if (sphere_list(s, n->kids[bvh->items[j]]->prim, t0, t1, &k))
                return -1;
        } else {
            const WNode *kid = n->kids[bvh->items[j]];
            double t0, t1;
            if (kid->kind == WN_PRIM) {
                if (eval_prim(kid->prim, r, s, st, &k))
                    return -1;
            } else {
                st->box_tests++;
                if (!box_window(&kid->box, r, tmin, *cut, &t0, &t1))
                    continue;
                if (eval_in(kid, r, t0, t1, s, st, &k))
                    return -1;
            }
        }
        if (k.count && take(s, acc, k, tmin, cut))
            return -1;
    }
    return 0;
}

/* The first hit through a BVH union at the root, front to back: a kid whose box the ray
 * enters after the best end so far cannot change that end (it cannot cover it), and a kid
 * wholly behind tmin cannot either, so both are skipped.  A wide node's crossed children
 * are pushed farthest first, so the nearest is taken next; a child popped after the cut
 * has moved in front of its entry is dropped.  oct is 8 for the SSE2 or plain box test
 * (bvh4_hit), else the octant of a non-axial ray for the AVX test, a constant where this
 * is inlined into a function compiled for AVX (first_hit_avx). */
KERNEL_INLINE int first_hit_walk(const WNode *n, const KRay *r, double tmin, CsgScratch *s,
                                 CsgStats *st, CsgEnd *hit, unsigned oct)
{
    const Bvh *bvh = n->bvh;
    List acc = {0, 0}, k;
    double cut = CSG_INF;
    for (uint32_t i = 0; i < bvh->nloose; i++)
        if (eval(n->kids[bvh->loose[i]], r, s, st, &k) || combine(s, WN_UNION, 0, &acc, k))
            return -1;
    const CsgEnd *best = first_visible(view(s, acc), tmin, CSG_INF);
    if (best)
        cut = best->t;
    Pending stack[BVH_STACK];
    int top = 0;
    Bvh4Ray w = bvh4_ray(r);
#if KERNEL_AVX
    Bvh4Ray4 v;
    if (oct < 8)
        bvh4_ray4(r, &v);
#endif
    if (oct < 8)
        w.oct = oct;
    uint64_t ref = 0;  /* the root */
    if (!bvh->nwide)
        goto done;
    for (;;) {
        if (bvh4_count(ref)) {
            if (first_hit_leaf(n, bvh4_index(ref), bvh4_count(ref), r, tmin, s, st, &acc, &cut))
                return -1;
        } else {
            const Bvh4Node *b = &bvh->wide[bvh4_index(ref)];
            double t0[4];
            st->box_tests += b->n;
#if KERNEL_AVX
            unsigned m = oct < 8 ? bvh4_hit_avx(b, &v, tmin, cut, oct, t0)
                                 : bvh4_hit(b, &w, tmin, cut, t0);
#else
            unsigned m = bvh4_hit(b, &w, tmin, cut, t0);
#endif
            unsigned ord = b->ord[w.oct];
            /* the crossed children pushed far first, in the binary tree's near-first order
             * for the ray's octant (written out: GCC keeps the loop) */
            top = push_child(stack, top, b, m, t0, ord >> 6);
            top = push_child(stack, top, b, m, t0, ord >> 4 & 3);
            top = push_child(stack, top, b, m, t0, ord >> 2 & 3);
            top = push_child(stack, top, b, m, t0, ord & 3);
            if (m) {
                /* the nearest, now on top, taken at once and found by branches: neighbouring
                 * rays take the same ones, so the next node loads while this one's test
                 * is still in flight, instead of waiting for the stack */
                while (!(m >> (ord & 3) & 1))
                    ord >>= 2;
                top--;
                ref = b->ref[ord & 3];
                continue;
            }
        }
        do {
            if (top == 0)
                goto done;
        } while (stack[--top].t0 > cut);
        ref = stack[top].ref;
    }
done:
    best = first_visible(view(s, acc), tmin, CSG_INF);
    if (merge_in_doubt(view(s, acc), best, tmin))
        return apart_first_hit(n, r, tmin, s, st, hit);
    if (best)
        *hit = *best;
    return best != NULL;
}

static int first_hit_sse(const WNode *n, const KRay *r, double tmin, CsgScratch *s,
                         CsgStats *st, CsgEnd *hit)
{
    return first_hit_walk(n, r, tmin, s, st, hit, 8);
}

#if KERNEL_AVX
__attribute__((target("avx")))
static int first_hit_avx(const WNode *n, const KRay *r, double tmin, CsgScratch *s,
                         CsgStats *st, CsgEnd *hit)
{
    switch ((unsigned)r->neg[0] | (unsigned)r->neg[1] << 1 | (unsigned)r->neg[2] << 2) {
    case 0: return first_hit_walk(n, r, tmin, s, st, hit, 0);
    case 1: return first_hit_walk(n, r, tmin, s, st, hit, 1);
    case 2: return first_hit_walk(n, r, tmin, s, st, hit, 2);
    case 3: return first_hit_walk(n, r, tmin, s, st, hit, 3);
    case 4: return first_hit_walk(n, r, tmin, s, st, hit, 4);
    case 5: return first_hit_walk(n, r, tmin, s, st, hit, 5);
    case 6: return first_hit_walk(n, r, tmin, s, st, hit, 6);
    default: return first_hit_walk(n, r, tmin, s, st, hit, 7);
    }
}
#endif

/* first_hit_walk, with the AVX box test, once per ray octant, for a non-axial ray where
 * the CPU has AVX (the same answer). */
static int first_hit_bvh(const WNode *n, const KRay *r, double tmin, CsgScratch *s,
                         CsgStats *st, CsgEnd *hit)
{
#if KERNEL_AVX
    if (!r->axial && kernel_avx())
        return first_hit_avx(n, r, tmin, s, st, hit);
#endif
    return first_hit_sse(n, r, tmin, s, st, hit);
}

#if KERNEL_AVX
__attribute__((target("avx")))
static void flat_spans4(const WNode *n, const KRay kr[4], const KRay4 *R, unsigned lanes,
                        CsgStats *st, CsgInterval *const out[4], size_t na[4]);

/* flat_kid for the rays `lanes` of kr (one octant, no zero direction component): n[i]
 * intervals of ray i into dst[i].  A primitive with a four-lane test (prim_query4) takes it
 * for all the rays at once; anything else goes ray by ray. */
AVX_INLINE void flat_kid4(const WNode *k, const KRay kr[4], const KRay4 *R, unsigned lanes,
                          CsgStats *st, CsgInterval *const dst[4], size_t n[4])
{
    int m[4];
    if (k->kind == WN_PRIM && prim_query4(k->prim, kr, R, lanes, st, dst, m)) {
        for (int i = 0; i < 4; i++)
            if (lanes >> i & 1)
                n[i] = windowed(&kr[i], dst[i], m[i]);
        return;
    }
    if (k->kind == WN_PRIM || __builtin_popcount(lanes) < 2) {
        for (int i = 0; i < 4; i++)
            if (lanes >> i & 1)
                n[i] = flat_kid(k, &kr[i], st, dst[i]);
        return;
    }
    /* a flat operation: flat_kid's box test in lanes, then its kids together */
    unsigned in = box4(&k->box, &kr[0], R,
                       _mm256_setr_pd(kr[0].wlo, kr[1].wlo, kr[2].wlo, kr[3].wlo),
                       _mm256_setr_pd(kr[0].whi, kr[1].whi, kr[2].whi, kr[3].whi)) & lanes;
    for (int i = 0; i < 4; i++)
        if (lanes >> i & 1)
            n[i] = 0;
    st->box_tests += (unsigned)__builtin_popcount(lanes);
    st->csg_evals += (unsigned)__builtin_popcount(in);
    if (in)
        flat_spans4(k, kr, R, in, st, dst, n);
}

/* flat_spans for the rays `lanes` of kr: na[i] intervals of ray i into out[i], each ray's
 * kids combined in flat_spans' order and stopping where it stops (an empty intersection or
 * difference tests no more kids), so the same lists and counters. */
__attribute__((target("avx")))
static void flat_spans4(const WNode *n, const KRay kr[4], const KRay4 *R, unsigned lanes,
                        CsgStats *st, CsgInterval *const out[4], size_t na[4])
{
    CsgInterval buf[4][2][FLAT_SPANS + 1];
    CsgInterval *acc[4], *res[4];
    for (int i = 0; i < 4; i++) {
        acc[i] = buf[i][0];
        res[i] = buf[i][1];
        na[i] = 0;  /* (the lanes' rays are not axial: no obb test) */
    }
    flat_kid4(n->kids[0], kr, R, lanes, st, acc, na);
    for (uint32_t c = 1; c < n->count; c++) {
        unsigned need = 0;
        for (int i = 0; i < 4; i++)
            if ((lanes >> i & 1) && (na[i] || n->kind == WN_UNION))
                need |= 1u << i;
        if (!need)
            break;
        size_t nk[4];
        flat_kid4(n->kids[c], kr, R, need, st, out, nk);
        for (int i = 0; i < 4; i++) {
            if (!(need >> i & 1))
                continue;
            if (nk[i] == 0) {
                if (n->kind == WN_INTERSECTION)
                    na[i] = 0;
                continue;
            }
            CsgSpans a = {na[i], acc[i]}, b = {nk[i], out[i]};
            na[i] = n->kind == WN_UNION          ? spans_union(&a, &b, res[i])
                    : n->kind == WN_INTERSECTION ? spans_intersection(&a, &b, res[i])
                                                 : spans_difference(&a, &b, res[i]);
            CsgInterval *t = acc[i];
            acc[i] = res[i];
            res[i] = t;
        }
        lanes = need;
    }
    for (int i = 0; i < 4; i++)
        for (size_t j = 0; j < na[i]; j++)
            out[i][j] = acc[i][j];
}

/* Is item j of BVH union n one that several rays test at once, with two rays or more in
 * lanes: a sphere (sphere_roots4), or a CSG kid evaluated in stack lists (flat_spans4)? */
static inline bool together4(const Bvh *bvh, const WNode *n, uint32_t j, unsigned lanes)
{
    if (__builtin_popcount(lanes) < 2)
        return false;
    if (bvh->sph[j].r2 == bvh->sph[j].r2)
        return true;
    const WNode *kid = n->kids[bvh->items[j]];
    return kid->kind != WN_PRIM && kid->flat;
}

/* first_hit_leaf for the rays `lanes` of kr at once, each with its own list, cut and
 * scratch: item after item, as each ray's own first_hit_leaf takes them.  A CSG kid
 * evaluated in stack lists (flat) is found for the rays whose window crosses its box
 * together (flat_spans4); any other item goes ray by ray.  A ray out of memory is added to
 * *dead and dropped. */
AVX_INLINE void first_hit_leaf4(const WNode *n, uint32_t first, uint32_t count,
                                const KRay kr[4], const KRay4 *R, double tmin,
                                CsgScratch *const s[4], CsgStats *st, List acc[4],
                                double cut[4], unsigned lanes, unsigned *dead)
{
    const Bvh *bvh = n->bvh;
    for (uint32_t j = first, end = first + count; j < end && lanes; j++) {
        uint32_t k = j;  /* a run of items for one ray at a time */
        while (k < end && !together4(bvh, n, k, lanes))
            k++;
        if (k > j) {
            for (int i = 0; i < 4; i++)
                if ((lanes >> i & 1) &&
                    first_hit_leaf(n, j, k - j, &kr[i], tmin, s[i], st, &acc[i], &cut[i])) {
                    *dead |= 1u << i;
                    lanes &= ~(1u << i);
                }
            j = k - 1;
            continue;
        }
        const BvhSphere *q = &bvh->sph[j];
        if (q->r2 == q->r2) {  /* first_hit_leaf's sphere, for the rays together */
            double t0[4], t1[4];
            st->prim_tests += (unsigned)__builtin_popcount(lanes);
            unsigned hit = sphere_roots4(q->c, q->r2, R, t0, t1) & lanes;
            for (int i = 0; i < 4; i++) {
                List l;
                if (!(hit >> i & 1) || t1[i] < kr[i].wlo || t0[i] > cut[i])
                    continue;
                if (sphere_list(s[i], n->kids[bvh->items[j]]->prim, t0[i], t1[i], &l) ||
                    take(s[i], &acc[i], l, tmin, &cut[i])) {
                    *dead |= 1u << i;
                    lanes &= ~(1u << i);
                }
            }
            continue;
        }
        const WNode *kid = n->kids[bvh->items[j]];
        /* the rays whose window crosses the kid's box (box_window in lanes): eval_in's
         * flat path */
        unsigned cross =
            box4(&kid->box, &kr[0], R, _mm256_set1_pd(tmin), _mm256_loadu_pd(cut)) & lanes;
        st->box_tests += (unsigned)__builtin_popcount(lanes);
        st->csg_evals += (unsigned)__builtin_popcount(cross);
        unsigned in = 0;
        for (int i = 0; i < 4; i++) {
            if (!(cross >> i & 1))
                continue;
            if (reserve(s[i], FLAT_SPANS + 1)) {
                *dead |= 1u << i;
                lanes &= ~(1u << i);
                continue;
            }
            in |= 1u << i;
        }
        if (!in)
            continue;
        CsgInterval *const out[4] = {in & 1 ? s[0]->buf + s[0]->top : NULL,
                                     in & 2 ? s[1]->buf + s[1]->top : NULL,
                                     in & 4 ? s[2]->buf + s[2]->top : NULL,
                                     in & 8 ? s[3]->buf + s[3]->top : NULL};
        size_t na[4];
        flat_spans4(kid, kr, R, in, st, out, na);
        for (int i = 0; i < 4; i++) {
            if (!(in >> i & 1) || na[i] == 0)
                continue;
            List l = {s[i]->top, na[i]};
            s[i]->top += na[i];
            if (take(s[i], &acc[i], l, tmin, &cut[i])) {
                *dead |= 1u << i;
                lanes &= ~(1u << i);
            }
        }
    }
}

#endif

#if KERNEL_AVX
/* A node waiting on first_hit_walk4's stack: its ref, the rays that crossed its box (bits)
 * and where each entered it (lane i: ray i). */
typedef struct Pending4 {
    __m256d t0;
    uint64_t ref;
    unsigned mask;
} Pending4;

/* first_hit_walk for four rays of octant oct at once, through the same tree: a node is
 * opened once for every ray that reaches it, its four boxes tested against the four rays,
 * lane i holding ray i and the same IEEE operations as bvh4_hit_avx's lane for that box, so
 * each ray crosses exactly the boxes its own walk crosses.  The walk's order is the nodes'
 * per-octant order, the same for every ray of the octant, so each ray meets its own crossed
 * children in its own order: a child that is the nearest for some rays is taken at once for
 * them (as their own walks take it), the rest wait on the stack with their rays' entries
 * and are dropped for a ray whose cut has moved in front of its entry (as a pop drops it).
 * So each ray tests the same leaves in the same order with the same cut: the same answer,
 * and the same counters.  A ray whose scratch runs out is marked failed and dropped. */
AVX_INLINE int first_hit_walk4(const WNode *n, const KRay kr[4], const KRay4 *R,
                               double tmin, CsgScratch *const s[4], CsgStats *st,
                               CsgEnd hit[4], bool got[4], unsigned oct)
{
    const Bvh *bvh = n->bvh;
    List acc[4];
    double cut[4];
    unsigned dead = 0;
    for (int i = 0; i < 4; i++) {
        List k;
        acc[i] = (List){0, 0};
        cut[i] = CSG_INF;
        for (uint32_t j = 0; j < bvh->nloose && !(dead >> i & 1); j++)
            if (eval(n->kids[bvh->loose[j]], &kr[i], s[i], st, &k) ||
                combine(s[i], WN_UNION, 0, &acc[i], k))
                dead |= 1u << i;
        const CsgEnd *best = first_visible(view(s[i], acc[i]), tmin, CSG_INF);
        if (best)
            cut[i] = best->t;
    }
    __m256d lomin = _mm256_set1_pd(tmin);
    Pending4 stack[BVH_STACK];
    int top = 0;
    uint64_t ref = 0;  /* the root, which every ray enters */
    unsigned mask = 0xfu & ~dead;
    if (!bvh->nwide)
        goto done;
    for (;;) {
        if (bvh4_count(ref)) {
            first_hit_leaf4(n, bvh4_index(ref), bvh4_count(ref), kr, R, tmin, s, st, acc,
                            cut, mask, &dead);
        } else {
            const Bvh4Node *b = &bvh->wide[bvh4_index(ref)];
            st->box_tests += (uint64_t)b->n * (uint64_t)__builtin_popcount(mask);
            __m256d hicut = _mm256_loadu_pd(cut);
            __m256d lo[4];
            unsigned m[4];
            for (int k = 0; k < 4; k++)  /* only the rays that reached b */
                m[k] = child4(b, k, R, oct, lomin, hicut, &lo[k]) & mask;
            unsigned ord = b->ord[oct], first = 4;
            for (int e = 3; e >= 0; e--) {  /* far first; the nearest crossed is taken */
                unsigned k = ord >> (2 * e) & 3;
                if (!m[k])
                    continue;
                if (first < 4)
                    stack[top++] = (Pending4){lo[first], b->ref[first], m[first]};
                first = k;
            }
            if (first < 4) {
                ref = b->ref[first];
                mask = m[first] & ~dead;
                if (mask)
                    continue;
            }
        }
        for (;;) {  /* the next waiting node with a ray whose cut has not passed its entry */
            if (top == 0)
                goto done;
            const Pending4 *p = &stack[--top];
            unsigned keep = (unsigned)_mm256_movemask_pd(
                _mm256_cmp_pd(p->t0, _mm256_loadu_pd(cut), _CMP_NGT_UQ));
            mask = p->mask & keep & ~dead;
            if (mask) {
                ref = p->ref;
                break;
            }
        }
    }
done:
    for (int i = 0; i < 4; i++) {
        if (dead >> i & 1) {
            got[i] = false;
            s[i]->failed = true;
            continue;
        }
        const CsgEnd *best = first_visible(view(s[i], acc[i]), tmin, CSG_INF);
        if (merge_in_doubt(view(s[i], acc[i]), best, tmin)) {
            got[i] = apart_first_hit(n, &kr[i], tmin, s[i], st, &hit[i]);
            continue;
        }
        got[i] = best != NULL;
        if (best)
            hit[i] = *best;
    }
    return 0;
}

/* The walk for the packet's octant.  GCC keeps one copy of first_hit_walk4 with oct a
 * variable rather than a copy per case; forcing eight (always_inline) ran 11% fewer
 * instructions on 10,000 spheres but took 22% longer, the code eight times as large. */
__attribute__((target("avx")))
static void first_hit4_avx(const WNode *n, const KRay kr[4], const KRay4 *R, double tmin,
                           CsgScratch *const s[4], CsgStats *st, CsgEnd hit[4], bool got[4],
                           unsigned oct)
{
    switch (oct) {
    case 0: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 0); break;
    case 1: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 1); break;
    case 2: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 2); break;
    case 3: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 3); break;
    case 4: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 4); break;
    case 5: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 5); break;
    case 6: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 6); break;
    default: first_hit_walk4(n, kr, R, tmin, s, st, hit, got, 7); break;
    }
}
#endif

/* n's nearest visible end past tmin, and before *hit's if got, into *hit: true if *hit is
 * set (got, or n has such an end).  Out of memory marks s failed. */
static bool nearer_hit(const WNode *n, const KRay *kr, double tmin, CsgScratch *s,
                       CsgStats *st, CsgEnd *hit, bool got)
{
    s->top = 0;
    List l;
    if (eval(n, kr, s, st, &l)) {
        s->failed = true;
        return got;
    }
    const CsgEnd *e = first_visible(view(s, l), tmin, got ? hit->t : CSG_INF);
    if (n->kind == WN_UNION && merge_in_doubt(view(s, l), e, tmin)) {
        CsgEnd a;
        if (apart_first_hit(n, kr, tmin, s, st, &a) && (!got || a.t < hit->t)) {
            *hit = a;
            return true;
        }
        return got;
    }
    if (e)
        *hit = *e;
    return got || e != NULL;
}

/* inlined into its one caller: a call and a second prologue fewer per camera ray */
KERNEL_INLINE bool solids_first_hit(const CsgWorld *w, const CsgRay *r, double tmin,
                                    CsgScratch *s, CsgStats *st, CsgEnd *hit)
{
    st->rays++;
    s->top = 0;
    KRay kr;
    kray_init(&kr, r);
    kr.wlo = tmin;
    if (w->napart) {  /* the merged solids, then each kept apart (split_apart) */
        bool got = w->view_root && nearer_hit(w->view_root, &kr, tmin, s, st, hit, false);
        for (size_t i = 0; i < w->napart; i++)
            got = nearer_hit(w->apart[i], &kr, tmin, s, st, hit, got);
        return got;
    }
    if (!w->root)
        return false;
    if (w->root->bvh) {
        int rc = first_hit_bvh(w->root, &kr, tmin, s, st, hit);
        if (rc < 0)
            s->failed = true;
        return rc > 0;
    }
    const WNode *n = w->root;
    if (n->flat) {
        /* a root of a few solids (mark_flat): eval's box test and eval_in's flat path, the
         * list in a local buffer rather than the scratch (the same intervals and counts) */
        st->box_tests++;
        double t0, t1;
        if (!box_hit(&n->box, &kr, &t0, &t1) || t1 < kr.wlo || t0 > kr.whi)
            return false;
        st->csg_evals++;
        CsgInterval buf[FLAT_SPANS + 1];
        CsgSpans sp = {flat_spans(n, &kr, st, buf), buf};
        const CsgEnd *e = first_visible(sp, tmin, CSG_INF);
        if (n->kind == WN_UNION && merge_in_doubt(sp, e, tmin))
            return apart_first_hit(n, &kr, tmin, s, st, hit);
        if (e)
            *hit = *e;
        return e != NULL;
    }
    return nearer_hit(n, &kr, tmin, s, st, hit, false);
}

/* Is box b wholly outside the cone from eye over the quadrilateral q[0..3]: all its corners
 * beyond one of the cone's four side planes, each by more than 1e-9 of its distance?  (A
 * ray's own box test errs by about 1e-16 of that.) */
static bool cone_misses_box(const CsgBox *b, const double eye[3], const double *const q[4])
{
    double mid[3] = {0, 0, 0};
    for (int k = 0; k < 4; k++)
        for (int a = 0; a < 3; a++)
            mid[a] += q[k][a];
    for (int k = 0; k < 4; k++) {
        const double *u = q[k], *v = q[(k + 1) % 4];
        double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                       u[0] * v[1] - u[1] * v[0]};
        double side = n[0] * mid[0] + n[1] * mid[1] + n[2] * mid[2];
        double nl = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (!(fabs(side) > 0) || !(nl > 0))
            return false;  /* a degenerate tile: no answer */
        bool out = true;
        for (int c = 0; c < 8 && out; c++) {
            double p[3] = {(c & 1 ? b->hi[0] : b->lo[0]) - eye[0],
                           (c & 2 ? b->hi[1] : b->lo[1]) - eye[1],
                           (c & 4 ? b->hi[2] : b->lo[2]) - eye[2]};
            double s = (n[0] * p[0] + n[1] * p[1] + n[2] * p[2]) * (side > 0 ? 1 : -1);
            double pl = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
            out = s < -1e-9 * nl * pl;  /* false for NaN or an infinite box */
        }
        if (out)
            return true;
    }
    return false;
}

bool csg_world_cone_misses(const CsgWorld *w, const double eye[3], const double *const dirs[4],
                           uint64_t rays, CsgStats *st)
{
    const WNode *n = w->root;
    if (!n || w->surfaces || w->napart || !st)
        return false;
    uint64_t boxes;  /* the box tests of a ray that crosses no box */
    CsgBox b;        /* and the boxes it is tested against, together */
    if (n->flat) {
        boxes = 1;  /* the root's (solids_first_hit) */
        b = n->box;
    } else if (n->bvh && n->bvh->nwide && !n->bvh->nloose) {
        /* the root node's children (first_hit_walk), their boxes as the walk has them
         * (rounded outward to single precision, so a little larger than the solids') */
        const Bvh4Node *r = &n->bvh->wide[0];
        boxes = r->n;
        b = box_empty();
        for (int k = 0; k < r->n; k++)
            for (int a = 0; a < 3; a++) {
                b.lo[a] = fmin(b.lo[a], r->bb[a][k]);
                b.hi[a] = fmax(b.hi[a], r->bb[3 + a][k]);
            }
    } else {
        return false;
    }
    if (!cone_misses_box(&b, eye, dirs))
        return false;
    st->rays += rays;
    st->box_tests += boxes * rays;
    return true;
}

/* The solids' first hit, then a nearer one on a surface (an open mesh, a polygon). */
bool csg_world_first_hit(const CsgWorld *w, const CsgRay *r, double tmin, CsgScratch *s,
                         CsgStats *st, CsgEnd *hit)
{
    if (!st) {
        CsgStats dummy;
        return csg_world_first_hit(w, r, tmin, s, &dummy, hit);
    }
    bool got = solids_first_hit(w, r, tmin, s, st, hit);
    if (!w->surfaces)
        return got;
    return mesh_surfaces_first_hit(w, r, tmin, got ? hit->t : CSG_INF, st, hit) || got;
}

#if KERNEL_AVX
/* The rays of r marked in `rays` (not 0) set up as KRays with window [wlo, whi[i]] (whi
 * NULL: unbounded) and in the lanes of *R: true when they share an octant with no zero
 * direction component, *oct that octant.  The other slots get a copy of a marked ray, so
 * every lane holds a ray of the octant. */
__attribute__((target("avx")))
static bool kray4_init(const CsgRay r[4], unsigned rays, double wlo, const double *whi,
                       KRay kr[4], KRay4 *R, unsigned *oct)
{
    /* kray_init's divisions and square root in four lanes (the same IEEE results) */
    const CsgRay *src[4];
    for (int i = 0; i < 4; i++)
        src[i] = rays >> i & 1 ? &r[i] : &r[__builtin_ctz(rays)];
    __m256d d[3], one = _mm256_set1_pd(1.0), inf = _mm256_set1_pd(CSG_INF);
    double inv[3][4], dd[4], dlen[4], idd[4], idlen[4];
    unsigned neg[3], axial = 0;  /* lane bits: inv < 0; some inv infinite */
    for (int a = 0; a < 3; a++) {
        d[a] = _mm256_setr_pd(src[0]->d[a], src[1]->d[a], src[2]->d[a], src[3]->d[a]);
        __m256d iv = one / d[a];
        R->o[a] = _mm256_setr_pd(src[0]->o[a], src[1]->o[a], src[2]->o[a], src[3]->o[a]);
        R->d[a] = d[a];
        R->inv[a] = iv;
        _mm256_storeu_pd(inv[a], iv);
        neg[a] = (unsigned)_mm256_movemask_pd(_mm256_cmp_pd(iv, _mm256_setzero_pd(), _CMP_LT_OQ));
        axial |= (unsigned)_mm256_movemask_pd(
            _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), iv), inf, _CMP_EQ_OQ));
    }
    __m256d vdd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2], vlen = _mm256_sqrt_pd(vdd);
    /* the four-ray tests' lanes, the same numbers as the KRays get */
    R->dd = vdd;
    R->dlen = vlen;
    R->idd = one / vdd;
    R->idlen = one / vlen;
    _mm256_storeu_pd(dd, vdd);
    _mm256_storeu_pd(dlen, vlen);
    _mm256_storeu_pd(idd, R->idd);
    _mm256_storeu_pd(idlen, R->idlen);
    bool together = !(axial & rays);
    *oct = 8;
    for (int i = 0; i < 4; i++) {
        double iv[3] = {inv[0][i], inv[1][i], inv[2][i]};
        unsigned o = (neg[0] >> i & 1) | (neg[1] >> i & 1) << 1 | (neg[2] >> i & 1) << 2;
        kray_fill(&kr[i], src[i], iv, dd[i], dlen[i], idd[i], idlen[i], o, axial >> i & 1);
        kr[i].wlo = wlo;
        if (whi)
            kr[i].whi = whi[i];
        if (!(rays >> i & 1))
            continue;
        if (*oct == 8)
            *oct = o;
        together &= o == *oct;
    }
    return together && *oct < 8;
}
#endif

#if KERNEL_AVX
/* solids_first_hit's flat path (a root of a few solids) for four rays at once. */
__attribute__((target("avx")))
static void flat_first4(const WNode *n, const KRay kr[4], const KRay4 *R, double tmin,
                        CsgScratch *const s[4], CsgStats *st, CsgEnd hit[4], bool got[4])
{
    /* eval's box test, ray by ray in lanes (the rays share the window kray4_init gave) */
    unsigned lanes =
        box4(&n->box, &kr[0], R, _mm256_set1_pd(kr[0].wlo), _mm256_set1_pd(kr[0].whi));
    st->box_tests += 4;
    st->csg_evals += (unsigned)__builtin_popcount(lanes);
    for (int i = 0; i < 4; i++)
        got[i] = false;
    if (!lanes)
        return;
    CsgInterval buf[4][FLAT_SPANS + 1];
    CsgInterval *const out[4] = {buf[0], buf[1], buf[2], buf[3]};
    size_t na[4];
    flat_spans4(n, kr, R, lanes, st, out, na);
    for (int i = 0; i < 4; i++) {
        if (!(lanes >> i & 1))
            continue;
        CsgSpans sp = {na[i], buf[i]};
        const CsgEnd *e = first_visible(sp, tmin, CSG_INF);
        if (n->kind == WN_UNION && merge_in_doubt(sp, e, tmin)) {
            got[i] = apart_first_hit(n, &kr[i], tmin, s[i], st, &hit[i]);
            continue;
        }
        got[i] = e != NULL;
        if (e)
            hit[i] = *e;
    }
}
#endif

void csg_world_first_hit4(const CsgWorld *w, const CsgRay r[4], double tmin,
                          CsgScratch *const s[4], CsgStats *st, CsgEnd hit[4], bool got[4])
{
#if KERNEL_AVX
    const WNode *n = w->root;
    KRay kr[4];
    KRay4 R;
    unsigned oct;
    if (n && (n->bvh || n->flat) && !w->surfaces && !w->napart && st && kernel_avx() &&
        kray4_init(r, 0xf, tmin, NULL, kr, &R, &oct)) {
        for (int i = 0; i < 4; i++)
            s[i]->top = 0;
        st->rays += 4;
        if (n->bvh) {
            first_hit4_avx(n, kr, &R, tmin, s, st, hit, got, oct);
            return;
        }
        flat_first4(n, kr, &R, tmin, s, st, hit, got);
        return;
    }
#endif
    for (int i = 0; i < 4; i++)
        got[i] = csg_world_first_hit(w, &r[i], tmin, s[i], st, &hit[i]);
}

/* A shadow ray stops at the first solid of a top-level union with a visible surface in the
 * window: POV-Ray's union keeps every child's surfaces, so any of them blocks. */
static int occluded_kid(const WNode *kid, const KRay *r, double tmin, double tmax,
                         CsgScratch *s, CsgStats *st)
{
    s->top = 0;
    List k;
    if (kid->kind == WN_PRIM) {
        if (eval_prim(kid->prim, r, s, st, &k))
            return -1;
    } else {
        double t0, t1;
        st->box_tests++;
        if (!box_window(&kid->box, r, tmin, tmax, &t0, &t1))
            return 0;
        if (kid->flat) {  /* eval_in's flat path, the list in a local buffer */
            st->csg_evals++;
            CsgInterval buf[FLAT_SPANS + 1];
            CsgSpans sp = {flat_spans(kid, r, st, buf), buf};
            return first_visible(sp, tmin, tmax) != NULL;
        }
        if (eval_in(kid, r, t0, t1, s, st, &k))
            return -1;
    }
    return first_visible(view(s, k), tmin, tmax) != NULL;
}

/* A sphere item of a BVH: is a surface of it strictly inside the window?  (A sphere's
 * surface is visible everywhere; the same answer as occluded_kid on the kid.) */
static inline bool sphere_occludes(const BvhSphere *q, const KRay *r, double tmin, double tmax)
{
    double t0, t1;
    return sphere_roots(q->c, q->r2, r, &t0, &t1) &&
           ((t0 > tmin && t0 < tmax) || (t1 > tmin && t1 < tmax));
}

/* Leaf items first..first+count of BVH union n: 1 with the blocking kid's index + 1 in
 * *hit, 0, or -1 when out of memory.  Spheres are tested here from the BVH's copy (most
 * miss, and a call per item would cost as much as the test); kid skip - 1 was tested
 * already and is passed over (skip 0: none). */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((noinline))
#endif
static int occluded_leaf(const WNode *n, uint32_t first, uint32_t count, const KRay *r,
                         double tmin, double tmax, uint32_t skip, CsgScratch *s, CsgStats *st,
                         uint32_t *hit)
{
    const Bvh *bvh = n->bvh;
    for (uint32_t j = first; j < first + count; j++) {
        const BvhSphere *q = &bvh->sph[j];
        int rc;
        if (q->r2 == q->r2) {
            st->prim_tests++;
            rc = sphere_occludes(q, r, tmin, tmax);
        } else {
            if (bvh->items[j] + 1 == skip)
                continue;
            rc = occluded_kid(n->kids[bvh->items[j]], r, tmin, tmax, s, st);
        }
        if (rc) {
            *hit = bvh->items[j] + 1;
            return rc;
        }
    }
    return 0;
}

/* The tree of BVH union n for a shadow ray: 1 with the blocking kid's index + 1 in *hit, 0,
 * or -1 when out of memory.  oct is 8 for the general box test (bvh4_hit), else the ray's
 * octant, a constant where this is inlined (shadow_hit4, or bvh4_hit_avx with avx, which
 * only a function compiled for AVX passes: occluded_avx). */
KERNEL_INLINE int occluded_tree(const WNode *n, const KRay *r, double tmin, double tmax,
                                uint32_t skip, CsgScratch *s, CsgStats *st, uint32_t *hit,
                                unsigned oct, bool avx)
{
    const Bvh *bvh = n->bvh;
    uint32_t stack[BVH_STACK];
    int top = 0;
    stack[top++] = 0;
    Bvh4Ray w = bvh4_ray(r);
#if KERNEL_AVX
    Bvh4Ray4 v;
    if (avx)
        bvh4_ray4(r, &v);
#else
    (void)avx;
#endif
#ifdef __SSE2__
    const __m128d wlo = _mm_set1_pd(tmin), whi = _mm_set1_pd(tmax);
#endif
    while (top > 0) {
        const Bvh4Node *b = &bvh->wide[stack[--top]];
        st->box_tests += b->n;
        unsigned m;
#ifdef __SSE2__
#if KERNEL_AVX
        if (oct < 8 && avx) {
            m = bvh4_hit_avx(b, &v, tmin, tmax, oct, NULL);
        } else
#endif
        if (oct < 8) {
            m = shadow_hit4(b, &w, wlo, whi, oct);
        } else
#endif
        {
            double t0[4];
            m = bvh4_hit(b, &w, tmin, tmax, t0);
        }
        for (; m; m &= m - 1) {
            int k = __builtin_ctz(m);
            uint32_t first = bvh4_index(b->ref[k]), cnt = bvh4_count(b->ref[k]);
            if (!cnt) {
                stack[top++] = first;
                continue;
            }
            int rc = occluded_leaf(n, first, cnt, r, tmin, tmax, skip, s, st, hit);
            if (rc)
                return rc;
        }
    }
    return 0;
}

/* A shadow ray through a BVH union: the unbounded kids, then the tree, stopping at the first
 * kid that blocks (1, its index + 1 in *hit; -1 when out of memory).  Kid skip - 1 is passed
 * over (0: none), as it has been tested.  The tree walk is compiled once per ray octant
 * (with SSE2, for rays without a zero direction component); avx as in occluded_tree. */
KERNEL_INLINE int occluded_walk(const WNode *n, const KRay *r, double tmin, double tmax,
                                uint32_t skip, CsgScratch *s, CsgStats *st, uint32_t *hit,
                                bool avx)
{
    const Bvh *bvh = n->bvh;
    for (uint32_t i = 0; i < bvh->nloose; i++) {
        uint32_t k = bvh->loose[i];
        int rc = k + 1 == skip ? 0 : occluded_kid(n->kids[k], r, tmin, tmax, s, st);
        if (rc) {
            *hit = k + 1;
            return rc;
        }
    }
    if (!bvh->nwide)
        return 0;
#ifdef __SSE2__
    if (!r->axial) {
        switch ((unsigned)r->neg[0] | (unsigned)r->neg[1] << 1 | (unsigned)r->neg[2] << 2) {
        case 0: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 0, avx);
        case 1: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 1, avx);
        case 2: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 2, avx);
        case 3: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 3, avx);
        case 4: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 4, avx);
        case 5: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 5, avx);
        case 6: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 6, avx);
        default: return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 7, avx);
        }
    }
#endif
    return occluded_tree(n, r, tmin, tmax, skip, s, st, hit, 8, avx);
}

static int occluded_sse(const WNode *n, const KRay *r, double tmin, double tmax,
                        uint32_t skip, CsgScratch *s, CsgStats *st, uint32_t *hit)
{
    return occluded_walk(n, r, tmin, tmax, skip, s, st, hit, false);
}

#if KERNEL_AVX
__attribute__((target("avx")))
static int occluded_avx(const WNode *n, const KRay *r, double tmin, double tmax,
                        uint32_t skip, CsgScratch *s, CsgStats *st, uint32_t *hit)
{
    return occluded_walk(n, r, tmin, tmax, skip, s, st, hit, true);
}
#endif

/* occluded_walk, with the AVX box test for a non-axial ray where the CPU has AVX (the
 * same answer). */
static int occluded_bvh(const WNode *n, const KRay *r, double tmin, double tmax, uint32_t skip,
                        CsgScratch *s, CsgStats *st, uint32_t *hit)
{
#if KERNEL_AVX
    if (!r->axial && kernel_avx())
        return occluded_avx(n, r, tmin, tmax, skip, s, st, hit);
#endif
    return occluded_sse(n, r, tmin, tmax, skip, s, st, hit);
}

/* The hinted kid first.  Its test is the one the walk would make, behind its own box for a
 * primitive (a kid of a BVH is reached only through boxes that hold its box, so a block
 * found here is one the walk would find); a kid tested in full this way is not tested
 * again.  A primitive whose box the ray misses is left in the walk, which repeats the cheap
 * test: its answer there is then the walk's own. */
static int occluded_hinted(const WNode *n, uint32_t h, const KRay *r, double tmin, double tmax,
                           CsgScratch *s, CsgStats *st, uint32_t *skip)
{
    const WNode *kid = n->kids[h - 1];
    *skip = 0;
    if (kid->kind == WN_PRIM) {
        double t0, t1;
        st->box_tests++;
        if (!box_window(&kid->box, r, tmin, tmax, &t0, &t1))
            return 0;
    }
    *skip = h;
    return occluded_kid(kid, r, tmin, tmax, s, st);
}

/* The solids' part of csg_world_occluded_hint: 1, 0, or -1 when out of memory. */
static int solids_occluded(const WNode *n, const KRay *r, double tmin, double tmax,
                           CsgScratch *s, CsgStats *st, uint32_t *hint)
{
    if (n->kind != WN_UNION)
        return occluded_kid(n, r, tmin, tmax, s, st);
    uint32_t skip = 0, h = *hint;
    int rc = 0;
    if (h >= 1 && h <= n->count && (rc = occluded_hinted(n, h, r, tmin, tmax, s, st, &skip)))
        return rc;
    if (n->bvh)
        return occluded_bvh(n, r, tmin, tmax, skip, s, st, hint);
    for (uint32_t i = 0; i < n->count; i++) {
        if (i + 1 == skip)
            continue;
        if ((rc = occluded_kid(n->kids[i], r, tmin, tmax, s, st))) {
            *hint = i + 1;
            return rc;
        }
    }
    return 0;
}

bool csg_world_occluded_hint(const CsgWorld *w, const CsgRay *ray, double tmin, double tmax,
                             CsgScratch *s, CsgStats *st, uint32_t *hint)
{
    if (!st || !hint) {  /* locals only on this path: the common one keeps none */
        CsgStats dummy;
        uint32_t none = 0;
        return csg_world_occluded_hint(w, ray, tmin, tmax, s, st ? st : &dummy,
                                       hint ? hint : &none);
    }
    st->rays++;
    if (w->surfaces && mesh_surfaces_occluded(w, ray, tmin, tmax, st))
        return true;
    if (!w->root)
        return false;
    KRay kr;
    kray_init(&kr, ray);
    kr.wlo = tmin;
    kr.whi = tmax;
    int rc = solids_occluded(w->root, &kr, tmin, tmax, s, st, hint);
    if (rc < 0)
        s->failed = true;
    return rc > 0;
}

#if KERNEL_AVX
/* A node waiting on occluded_tree4's stack, with the rays that crossed its box (bits). */
typedef struct Waiting4 { uint32_t node; unsigned mask; } Waiting4;

/* occluded_kid's flat path for the rays `lanes` of kr, each with its own window: the rays
 * that flat operation k blocks, its box tested per ray and its kids for those rays at once
 * (flat_spans4). */
AVX_INLINE unsigned occluded_flat4(const WNode *k, const KRay kr[4], const KRay4 *R,
                                   double tmin, const double tmax[4], CsgScratch *const s[4],
                                   CsgStats *st, unsigned lanes)
{
    unsigned blocked = 0;
    for (int i = 0; i < 4; i++)
        if (lanes >> i & 1)
            s[i]->top = 0;
    /* box_window ray by ray, in lanes */
    unsigned in =
        box4(&k->box, &kr[0], R, _mm256_set1_pd(tmin), _mm256_loadu_pd(tmax)) & lanes;
    st->box_tests += (unsigned)__builtin_popcount(lanes);
    st->csg_evals += (unsigned)__builtin_popcount(in);
    if (!in)
        return 0;
    CsgInterval buf[4][FLAT_SPANS + 1];
    CsgInterval *const out[4] = {buf[0], buf[1], buf[2], buf[3]};
    size_t na[4];
    flat_spans4(k, kr, R, in, st, out, na);
    for (int i = 0; i < 4; i++)
        if ((in >> i & 1) && first_visible((CsgSpans){na[i], buf[i]}, tmin, tmax[i]) != NULL)
            blocked |= 1u << i;
    return blocked;
}

/* occluded_leaf for the rays `lanes` of kr, each with its own window and skip: the rays a
 * leaf item blocks, item after item as each ray's own occluded_leaf takes them (its kid's
 * index + 1 in hit[i]).  A CSG kid evaluated in stack lists is found for the rays whose
 * window crosses its box together (flat_spans4, as occluded_kid's flat path); any other
 * item goes ray by ray.  A ray out of memory goes to *oom and counts as done. */
AVX_INLINE unsigned occluded_leaf4(const WNode *n, uint32_t first, uint32_t count,
                                   const KRay kr[4], const KRay4 *R, double tmin,
                                   const double tmax[4],
                                   const uint32_t skip[4], CsgScratch *const s[4],
                                   CsgStats *st, unsigned lanes, uint32_t hit[4], unsigned *oom)
{
    const Bvh *bvh = n->bvh;
    unsigned done = 0;
    for (uint32_t j = first, end = first + count; j < end && (lanes & ~done); j++) {
        unsigned open = lanes & ~done;
        uint32_t k = j;  /* a run of items for one ray at a time */
        while (k < end && !together4(bvh, n, k, open))
            k++;
        if (k > j) {
            for (int i = 0; i < 4; i++) {
                if (!(open >> i & 1))
                    continue;
                int rc = occluded_leaf(n, j, k - j, &kr[i], tmin, tmax[i], skip[i], s[i], st,
                                       &hit[i]);
                if (rc < 0)
                    *oom |= 1u << i;
                if (rc)
                    done |= 1u << i;
            }
            j = k - 1;
            continue;
        }
        const BvhSphere *q = &bvh->sph[j];
        if (q->r2 == q->r2) {  /* occluded_leaf's sphere (sphere_occludes), the rays together */
            double t0[4], t1[4];
            st->prim_tests += (unsigned)__builtin_popcount(open);
            unsigned hit4 = sphere_roots4(q->c, q->r2, R, t0, t1) & open;
            for (int i = 0; i < 4; i++)
                if ((hit4 >> i & 1) && ((t0[i] > tmin && t0[i] < tmax[i]) ||
                                        (t1[i] > tmin && t1[i] < tmax[i]))) {
                    hit[i] = bvh->items[j] + 1;
                    done |= 1u << i;
                }
            continue;
        }
        unsigned test = 0;  /* the rays for which the kid was not the hinted one */
        for (int i = 0; i < 4; i++)
            if ((open >> i & 1) && bvh->items[j] + 1 != skip[i])
                test |= 1u << i;
        unsigned b = occluded_flat4(n->kids[bvh->items[j]], kr, R, tmin, tmax, s, st, test);
        for (int i = 0; i < 4; i++)
            if (b >> i & 1)
                hit[i] = bvh->items[j] + 1;
        done |= b;
    }
    return done;
}

/* occluded_tree for the rays `live` of kr (bits; one octant oct, no zero direction
 * component) at once: a node is opened once for the rays that reach it, its boxes tested
 * against them in four lanes (bvh4_hit_avx's operations per lane, each ray's own window
 * tmin to tmax[i]), and a ray leaves the walk when a leaf blocks it.  Each ray's answer is
 * a boolean its own walk would give, as it meets every box it crosses; the kid that blocked
 * goes to hit[i].  Returns the rays blocked, or sets *oom for a ray out of memory (then
 * dropped). */
AVX_INLINE unsigned occluded_tree4(const WNode *n, const KRay kr[4], const KRay4 *R,
                                   double tmin, const double tmax[4], const uint32_t skip[4],
                                   CsgScratch *const s[4], CsgStats *st, unsigned live,
                                   uint32_t hit[4], unsigned *oom, unsigned oct)
{
    const Bvh *bvh = n->bvh;
    __m256d lomin = _mm256_set1_pd(tmin), himax = _mm256_loadu_pd(tmax);
    unsigned done = 0;
    Waiting4 stack[BVH_STACK];
    int top = 0;
    stack[top++] = (Waiting4){0, live};
    while (top > 0 && (live & ~done)) {
        Waiting4 wt = stack[--top];
        unsigned mask = wt.mask & ~done;
        if (!mask)
            continue;
        const Bvh4Node *b = &bvh->wide[wt.node];
        st->box_tests += (uint64_t)b->n * (uint64_t)__builtin_popcount(mask);
        for (int k = 0; k < b->n; k++) {
            __m256d lo;
            unsigned m = child4(b, k, R, oct, lomin, himax, &lo) & mask & ~done;
            if (!m)
                continue;
            uint32_t first = bvh4_index(b->ref[k]), cnt = bvh4_count(b->ref[k]);
            if (!cnt) {
                stack[top++] = (Waiting4){first, m};
                continue;
            }
            done |= occluded_leaf4(n, first, cnt, kr, R, tmin, tmax, skip, s, st, m, hit,
                                   oom);
        }
    }
    return done & ~*oom;
}

__attribute__((target("avx")))
static unsigned occluded4_avx(const WNode *n, const KRay kr[4], const KRay4 *R,
                              double tmin, const double tmax[4], const uint32_t skip[4],
                              CsgScratch *const s[4], CsgStats *st, unsigned live,
                              uint32_t hit[4], unsigned *oom, unsigned oct)
{
    switch (oct) {
    case 0: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 0);
    case 1: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 1);
    case 2: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 2);
    case 3: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 3);
    case 4: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 4);
    case 5: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 5);
    case 6: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 6);
    default: return occluded_tree4(n, kr, R, tmin, tmax, skip, s, st, live, hit, oom, 7);
    }
}
#endif

#if KERNEL_AVX
/* occluded_flat4 for a flat operation at the root. */
__attribute__((target("avx")))
static unsigned occluded_root4(const WNode *n, const KRay kr[4], const KRay4 *R,
                               double tmin, const double tmax[4], CsgScratch *const s[4],
                               CsgStats *st, unsigned lanes)
{
    return occluded_flat4(n, kr, R, tmin, tmax, s, st, lanes);
}
#endif

void csg_world_occluded_hint4(const CsgWorld *w, const CsgRay r[4], unsigned rays, double tmin,
                              const double tmax[4], CsgScratch *const s[4], CsgStats *st,
                              uint32_t *hint, bool blocked[4])
{
    for (int i = 0; i < 4; i++)
        blocked[i] = false;
    if (!(rays & 0xfu))
        return;
#if KERNEL_AVX
    const WNode *n = w->root;
    KRay kr[4];
    KRay4 R;
    unsigned oct;
    if (n && n->kind != WN_UNION && n->flat && !w->surfaces && st && kernel_avx() &&
        kray4_init(r, rays, tmin, tmax, kr, &R, &oct)) {
        /* a flat operation at the root: occluded_kid's flat path, the rays at once */
        st->rays += (unsigned)__builtin_popcount(rays & 0xfu);
        unsigned b = occluded_root4(n, kr, &R, tmin, tmax, s, st, rays & 0xfu);
        for (int i = 0; i < 4; i++)
            blocked[i] = b >> i & 1;
        return;
    }
    if (n && n->kind == WN_UNION && n->bvh && n->bvh->nwide && !w->surfaces && st && hint &&
        kernel_avx() && kray4_init(r, rays, tmin, tmax, kr, &R, &oct)) {
        {
            /* each ray as solids_occluded takes it: the hinted kid, the unbounded kids, then
             * the tree (for the rays still open, together) */
            uint32_t skip[4] = {0, 0, 0, 0}, hit[4] = {0, 0, 0, 0}, h = *hint;
            unsigned open = 0, oom = 0, hinted = 0, by_hint = 0;
            const Bvh *bvh = n->bvh;
            if (h >= 1 && h <= n->count && n->kids[h - 1]->flat &&
                __builtin_popcount(rays & 0xfu) > 1) {
                /* occluded_hinted on a flat operation (occluded_kid's flat path) for the
                 * rays together */
                hinted = rays & 0xfu;
                by_hint = occluded_flat4(n->kids[h - 1], kr, &R, tmin, tmax, s, st, hinted);
            }
            for (int i = 0; i < 4; i++) {
                if (!(rays >> i & 1))
                    continue;
                st->rays++;
                double t0 = tmin, t1 = tmax[i];
                int rc = 0;
                if (hinted >> i & 1) {
                    skip[i] = h;
                    rc = by_hint >> i & 1;
                } else {
                    s[i]->top = 0;
                    if (h >= 1 && h <= n->count)
                        rc = occluded_hinted(n, h, &kr[i], t0, t1, s[i], st, &skip[i]);
                }
                for (uint32_t j = 0; !rc && j < bvh->nloose; j++) {
                    uint32_t k = bvh->loose[j];
                    if (k + 1 != skip[i] &&
                        (rc = occluded_kid(n->kids[k], &kr[i], t0, t1, s[i], st)) > 0)
                        hit[i] = k + 1;
                }
                if (rc < 0)
                    oom |= 1u << i;
                else if (rc)
                    blocked[i] = true;
                else
                    open |= 1u << i;
            }
            unsigned got = open ? occluded4_avx(n, kr, &R, tmin, tmax, skip, s, st, open, hit,
                                                &oom, oct)
                                : 0;
            for (int i = 0; i < 4; i++) {
                if (got >> i & 1)
                    blocked[i] = true;
                if (oom >> i & 1)
                    s[i]->failed = true;
                if (blocked[i] && hit[i])
                    *hint = hit[i];  /* the last blocker in ray order, as one by one */
            }
            return;
        }
    }
#endif
    for (int i = 0; i < 4; i++)
        if (rays >> i & 1)
            blocked[i] = csg_world_occluded_hint(w, &r[i], tmin, tmax[i], s[i], st, hint);
}

bool csg_world_occluded(const CsgWorld *w, const CsgRay *r, double tmin, double tmax,
                        CsgScratch *s, CsgStats *st)
{
    return csg_world_occluded_hint(w, r, tmin, tmax, s, st, NULL);
}

