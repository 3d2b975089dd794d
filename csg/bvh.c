/* bvh.c - bounding volume hierarchies over the kids of large unions (the scene's top level,
 * loops of thousands of solids) and over the triangles of meshes, built top-down with the
 * surface-area heuristic over binned centroids.  Unbounded kids stay out of the tree and are
 * tested on every ray. */
#include "kernel.h"

#include <math.h>
#include <string.h>

enum { BINS = 16, LEAF_MAX = 4, ONE_AXIS_ABOVE = 4096 };

/* SAH costs, relative to one box test: evaluating a kid is dearer than testing its box. */
#define COST_BOX 1.0
#define COST_KID 4.0

typedef struct Item { CsgBox box; double c[3]; uint32_t kid; } Item;

static double area(const CsgBox *b)
{
    double x = b->hi[0] - b->lo[0], y = b->hi[1] - b->lo[1], z = b->hi[2] - b->lo[2];
    if (!(x >= 0 && y >= 0 && z >= 0))
        return 0.0;
    return 2.0 * (x * y + y * z + z * x);
}

/* box_extend, here where the builder's inner loops can inline it. */
static inline void grow(CsgBox *b, const CsgBox *c)
{
    for (int i = 0; i < 3; i++) {
        b->lo[i] = c->lo[i] < b->lo[i] ? c->lo[i] : b->lo[i];
        b->hi[i] = c->hi[i] > b->hi[i] ? c->hi[i] : b->hi[i];
    }
}

typedef struct Builder {
    Item *items;
    BvhNode *nodes;
    uint32_t nnodes;
    double cost_item;   /* SAH cost of testing one item, relative to a box test */
    uint32_t leaf_max;  /* a node with at most this many items may be a leaf */
} Builder;

/* Finds the best binned split of items[lo..hi); returns false if a leaf is cheaper. */
static bool best_split(const Builder *b, uint32_t lo, uint32_t hi, const CsgBox *box,
                       int *axis_out, double *pos_out)
{
    CsgBox cb = box_empty();
    for (uint32_t i = lo; i < hi; i++)
        for (int k = 0; k < 3; k++) {
            if (b->items[i].c[k] < cb.lo[k]) cb.lo[k] = b->items[i].c[k];
            if (b->items[i].c[k] > cb.hi[k]) cb.hi[k] = b->items[i].c[k];
        }
    double best = b->cost_item * (hi - lo);  /* the cost of a leaf, relative to the parent area */
    bool found = false;
    double parea = area(box);
    /* a large node bins only along its centroids' longest axis: a third of the work, and on
     * meshes (where nodes are large) nearly the same tree */
    int widest = 0;
    for (int k = 1; k < 3; k++)
        if (cb.hi[k] - cb.lo[k] > cb.hi[widest] - cb.lo[widest])
            widest = k;
    bool one_axis = hi - lo > ONE_AXIS_ABOVE;
    for (int axis = 0; axis < 3; axis++) {
        double ext = cb.hi[axis] - cb.lo[axis];
        if (!(ext > 0) || (one_axis && axis != widest))
            continue;
        CsgBox bb[BINS];
        uint32_t cnt[BINS] = {0};
        for (int k = 0; k < BINS; k++)
            bb[k] = box_empty();
        double scale = BINS / ext;
        for (uint32_t i = lo; i < hi; i++) {
            int k = (int)((b->items[i].c[axis] - cb.lo[axis]) * scale);
            k = k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
            cnt[k]++;
            grow(&bb[k], &b->items[i].box);
        }
        /* the areas and counts right of every split, swept once from the right */
        double rarea[BINS];
        uint32_t rcnt[BINS];
        CsgBox r = box_empty(), l = box_empty();
        uint32_t nr = 0, nl = 0;
        for (int k = BINS - 1; k > 0; k--) {
            grow(&r, &bb[k]);
            nr += cnt[k];
            rarea[k] = area(&r);
            rcnt[k] = nr;
        }
        for (int split = 1; split < BINS; split++) {
            grow(&l, &bb[split - 1]);
            nl += cnt[split - 1];
            if (!nl || !rcnt[split])
                continue;
            double cost = 2 * COST_BOX + b->cost_item * (area(&l) * nl + rarea[split] *
                                                         rcnt[split]) /
                                             (parea > 0 ? parea : 1.0);
            if (cost < best) {
                best = cost;
                *axis_out = axis;
                *pos_out = cb.lo[axis] + ext * split / BINS;
                found = true;
            }
        }
    }
    return found;
}

/* Past this depth splits are medians, so traversal stacks stay small (BVH_STACK in world.c). */
enum { SAH_DEPTH = 40 };

static void build_node(Builder *b, uint32_t node, uint32_t lo, uint32_t hi, int depth)
{
    BvhNode *n = &b->nodes[node];
    n->box = box_empty();
    for (uint32_t i = lo; i < hi; i++)
        grow(&n->box, &b->items[i].box);
    int axis = 0;
    double pos = 0;
    if (hi - lo > b->leaf_max && depth >= SAH_DEPTH) {
        axis = -1;
    } else if (hi - lo <= b->leaf_max || !best_split(b, lo, hi, &n->box, &axis, &pos)) {
        if (hi - lo > b->leaf_max) {  /* no useful split (all centroids equal): halve anyway */
            axis = -1;
        } else {
            n->first = lo;
            n->count = hi - lo;
            return;
        }
    }
    uint32_t mid = lo;
    if (axis >= 0) {
        for (uint32_t i = lo; i < hi; i++)
            if (b->items[i].c[axis] < pos) {
                Item t = b->items[i];
                b->items[i] = b->items[mid];
                b->items[mid++] = t;
            }
    }
    if (mid == lo || mid == hi)
        mid = lo + (hi - lo) / 2;
    uint32_t left = b->nnodes;
    b->nnodes += 2;
    n->first = left;
    n->count = 0;
    build_node(b, left, lo, mid, depth + 1);
    build_node(b, left + 1, mid, hi, depth + 1);
}

Bvh *bvh_build_fn(CsgArena *a, uint32_t n, BvhBoxFn box_of, const void *ctx, double cost_item,
                  uint32_t leaf_max)
{
    Bvh *bvh = csg_arena_alloc(a, sizeof *bvh);
    size_t isz = (n ? n : 1) * sizeof(Item);
    Item *items = csg_mem_realloc(a->mem, NULL, 0, isz);
    uint32_t *loose = csg_arena_alloc(a, (n ? n : 1) * sizeof *loose);
    if (!bvh || !items || !loose) {
        csg_mem_free(a->mem, items, isz);
        return NULL;
    }
    uint32_t m = 0;
    for (uint32_t i = 0; i < n; i++) {
        CsgBox bx;
        box_of(ctx, i, &bx);
        bool finite = true;
        for (int k = 0; k < 3; k++)
            finite &= isfinite(bx.lo[k]) && isfinite(bx.hi[k]);
        if (!finite) {
            loose[bvh->nloose++] = i;
            continue;
        }
        items[m].box = bx;
        for (int k = 0; k < 3; k++)
            items[m].c[k] = (bx.lo[k] + bx.hi[k]) / 2;
        items[m++].kid = i;
    }
    bvh->loose = loose;
    /* nodes are built in the heap for the worst case (2m - 1) and kept at their real count */
    size_t nsz = (2 * (size_t)m + 1) * sizeof(BvhNode);
    BvhNode *nodes = csg_mem_realloc(a->mem, NULL, 0, nsz);
    bvh->items = csg_arena_alloc(a, (m ? m : 1) * sizeof *bvh->items);
    bool ok = nodes && bvh->items;
    if (ok && m) {
        Builder b = {items, nodes, 1, cost_item, leaf_max};
        build_node(&b, 0, 0, m, 0);
        bvh->nnodes = b.nnodes;
        for (uint32_t i = 0; i < m; i++)
            bvh->items[i] = items[i].kid;
    }
    bvh->nodes = ok ? csg_arena_alloc(a, (bvh->nnodes ? bvh->nnodes : 1) * sizeof(BvhNode))
                    : NULL;
    if (bvh->nodes && bvh->nnodes)
        memcpy(bvh->nodes, nodes, bvh->nnodes * sizeof(BvhNode));
    csg_mem_free(a->mem, nodes, nodes ? nsz : 0);
    csg_mem_free(a->mem, items, isz);
    return bvh->nodes ? bvh : NULL;
}

static void box_at(const void *ctx, uint32_t i, CsgBox *out)
{
    *out = *((const CsgBox *const *)ctx)[i];
}

Bvh *bvh_build(CsgArena *a, const CsgBox *const *boxes, uint32_t n)
{
    return bvh_build_fn(a, n, box_at, boxes, COST_KID, LEAF_MAX);
}
