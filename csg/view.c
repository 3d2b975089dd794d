/* view.c - the world as the rays of one frustum see it (csg_view_*, csg.h): a copy of the
 * top-level union's 4-wide BVH without the boxes that no ray of the frustum can cross.
 *
 * Why the answers are the same bit for bit (csg_view_first_hit walks the copy with the
 * world's own walk):
 *   - A box is dropped only when it lies outside a plane of the frustum by far more than
 *     rounding (CSG_EPS_VIEW), so every ray of the frustum fails its slab test: dropping it
 *     removes a failed test and nothing else.  A node all of whose children are dropped is
 *     dropped too: a ray entering it would have found nothing to take.
 *   - The children kept stay in the walk's near-first order (each octant's order with the
 *     dropped slots taken out), so crossed children are pushed and taken as before.
 *   - A node N left with a single child C that is itself a node is passed over: N's slot in
 *     its parent keeps N's box and points at C.  The walk used to enter N, find C the only
 *     child it could cross and take it at once; now it enters C straight away with the
 *     same window.  Had it not crossed C, it crosses none of C's children either: their
 *     boxes lie inside C's, and the slab test's rounded differences and products are
 *     monotonic in a face's coordinate, so a child's entry is never before C's nor its exit
 *     after.  A single child that is a leaf is not passed over: its items would then be
 *     tested where the walk used to skip them.
 * So the walk visits the same leaves in the same order with the same cut, and only box
 * tests fail less often (the counters show fewer). */
#include "kernel.h"

#include <math.h>
#include <string.h>

/* The copy's largest size, in nodes (256 bytes each): past it, culling costs more than the
 * walks it saves, so the view falls back to the world. */
enum { VIEW_MAX_NODES = 1024, VIEW_MIN_NODES = 64 };

static const uint64_t DEAD = UINT64_MAX;  /* no child survives */

CsgView *csg_view_new(const CsgWorld *w, CsgMem *mem)
{
    if (!w->root || !w->root->bvh || !w->root->bvh->nwide)
        return NULL;  /* nothing a view could leave out */
    CsgView *v = csg_mem_realloc(mem, NULL, 0, sizeof *v);
    if (!v)
        return NULL;
    memset(v, 0, sizeof *v);
    v->w = w;
    v->mem = mem;
    return v;
}

void csg_view_free(CsgView *v)
{
    if (!v)
        return;
    csg_mem_free(v->mem, v->raw, v->rawsize);
    csg_mem_free(v->mem, v, sizeof *v);
}

/* Room for at least need nodes (the ones made so far kept); false when out of memory or
 * past the budget. */
static bool grow(CsgView *v, uint32_t need, uint32_t made)
{
    if (need <= v->cap)
        return true;
    if (need > VIEW_MAX_NODES)
        return false;
    uint32_t cap = v->cap ? v->cap : VIEW_MIN_NODES;
    while (cap < need)
        cap *= 2;
    size_t align = _Alignof(Bvh4Node), size = (size_t)cap * sizeof(Bvh4Node) + align - 1;
    char *raw = csg_mem_realloc(v->mem, NULL, 0, size);
    if (!raw)
        return false;
    Bvh4Node *nodes = (Bvh4Node *)(raw + (align - (uintptr_t)raw % align) % align);
    if (made)
        memcpy(nodes, v->nodes, made * sizeof *nodes);
    csg_mem_free(v->mem, v->raw, v->rawsize);
    v->raw = raw;
    v->rawsize = size;
    v->nodes = nodes;
    v->cap = cap;
    return true;
}

/* Four doubles, one per child of a wide node: GCC and clang's vector extension, which
 * x86-64's baseline compiles to pairs of SSE2 instructions. */
typedef double V4 __attribute__((vector_size(32), may_alias));
typedef long long L4 __attribute__((vector_size(32)));

/* A plane of the frustum as the cull tests it: the face rows holding each axis's farthest
 * corner along the normal (hi where the normal's component is positive), and the bound below
 * which a box is outside: w less CSG_EPS_VIEW of |w| + |n| R, where R bounds every
 * coordinate of the tree (its root's boxes), so the margin covers the rounding of n . x. */
typedef struct Plane { double n[3], thr; int row[3]; } Plane;

static void plane_of(const double h[4], double r, Plane *p)
{
    double m = fabs(h[3]);
    for (int i = 0; i < 3; i++) {
        p->n[i] = h[i];
        p->row[i] = h[i] > 0 ? 3 + i : i;
        m += fabs(h[i]) * r;
    }
    p->thr = h[3] - CSG_EPS_VIEW * m;
}

/* Face row r of b: the four children's values, 32-byte aligned (Bvh4Node). */
#define ROW(b, r) (*(const V4 *)(b)->bb[r])

/* The children of b that lie wholly outside some plane, as bits 0..3: n . x < thr at their
 * farthest corners.  A NaN keeps the box (the comparison fails). */
static unsigned outside(const Plane *pl, int np, const Bvh4Node *b)
{
    L4 out = {0, 0, 0, 0};
    for (int p = 0; p < np; p++) {
        const Plane *q = &pl[p];
        V4 s = q->n[0] * ROW(b, q->row[0]) + q->n[1] * ROW(b, q->row[1]) +
               q->n[2] * ROW(b, q->row[2]);
        out |= s < q->thr;
    }
    return (out[0] ? 1u : 0) | (out[1] ? 2u : 0) | (out[2] ? 4u : 0) | (out[3] ? 8u : 0);
}

typedef struct Cull {
    CsgView *v;
    const Bvh4Node *src;
    Plane pl[CSG_FRUSTUM_PLANES];
    int np;
    uint32_t n;   /* nodes made */
    bool full;    /* over budget or out of memory: the view is given up */
} Cull;

/* Wide node idx of the world as the frustum sees it, as the ref its parent's slot takes:
 * DEAD when nothing in it survives, a child's ref when it is passed over, else a new node
 * (node 0 for the root, which is never passed over). */
static uint64_t cull(Cull *c, uint32_t idx, bool root)
{
    const Bvh4Node *b = &c->src[idx];
    uint64_t ref[4];
    unsigned alive = 0, count = 0, last = 0, out = outside(c->pl, c->np, b);
    for (int k = 0; k < b->n && !c->full; k++) {
        if (out >> k & 1)
            continue;
        ref[k] = b->ref[k];
        if (!bvh4_count(ref[k]) && (ref[k] = cull(c, bvh4_index(ref[k]), false)) == DEAD)
            continue;
        alive |= 1u << k;
        count++;
        last = (unsigned)k;
    }
    if (c->full || (!root && count == 0))
        return DEAD;
    if (!root && count == 1 && !bvh4_count(b->ref[last]))
        return ref[last];  /* pass N over: its slot points at its one child node */
    uint32_t me = 0;
    if (!root) {
        if (!grow(c->v, c->n + 1, c->n)) {
            c->full = true;
            return DEAD;
        }
        me = c->n++;
    }
    Bvh4Node *d = &c->v->nodes[me];
    int map[4] = {-1, -1, -1, -1};
    unsigned m = 0;
    for (unsigned k = 0; k < 4; k++) {
        if (!(alive >> k & 1))
            continue;
        map[k] = (int)m;
        for (int f = 0; f < 6; f++)
            d->bb[f][m] = b->bb[f][k];
        d->ref[m++] = ref[k];
    }
    d->n = (uint8_t)m;
    for (unsigned k = m; k < 4; k++) {
        for (int f = 0; f < 6; f++)
            d->bb[f][k] = f < 3 ? CSG_INF : -CSG_INF;
        d->ref[k] = 0;
    }
    for (int oct = 0; oct < 8; oct++) {  /* the old order with the dropped slots taken out */
        unsigned ord = 0, len = 0;
        for (unsigned e = 0; e < 4; e++) {
            int s = map[b->ord[oct] >> (2 * e) & 3];
            if (s >= 0)
                ord |= (unsigned)s << (2 * len++);
        }
        for (unsigned k = m; k < 4; k++)
            ord |= k << (2 * len++);
        d->ord[oct] = (uint8_t)ord;
    }
    return me;
}

void csg_view_aim(CsgView *v, const CsgFrustum *f)
{
    v->culled = false;
    const WNode *root = v->w->root;
    if (!f || !root || !root->bvh || !root->bvh->nwide || !grow(v, 1, 0))
        return;
    Cull c = {.v = v, .src = root->bvh->wide, .n = 1};
    const Bvh4Node *top = &c.src[0];
    double r = 0;  /* the largest coordinate of the tree: its root's boxes hold it all */
    for (int k = 0; k < top->n; k++)
        for (int i = 0; i < 6; i++)
            r = fmax(r, fabs(top->bb[i][k]));
    c.np = f->n < CSG_FRUSTUM_PLANES ? f->n : CSG_FRUSTUM_PLANES;
    for (int p = 0; p < c.np; p++)
        plane_of(f->plane[p], r, &c.pl[p]);
    cull(&c, 0, true);
    if (c.full)
        return;
    v->bvh = *root->bvh;
    v->bvh.wide = v->nodes;
    v->bvh.nwide = v->nodes[0].n ? c.n : 0;
    v->root = *root;
    v->root.bvh = &v->bvh;
    v->culled = true;
}
