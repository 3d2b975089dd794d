/* bvh.c - bounding volume hierarchies over the kids of large unions (the scene's top level,
 * loops of thousands of solids) and over the triangles of meshes, built top-down with the
 * surface-area heuristic over binned centroids.  Unbounded kids stay out of the tree and are
 * tested on every ray. */
#include "kernel.h"

#include <math.h>
#include <string.h>

enum { BINS = 16, LEAF_MAX = 4 };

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
    for (int axis = 0; axis < 3; axis++) {
        double ext = cb.hi[axis] - cb.lo[axis];
        if (!(ext > 0))
            continue;
        CsgBox bb[BINS];
        uint32_t cnt[BINS] = {0};
        for (int k = 0; k < BINS; k++)
            bb[k] = box_empty();
        for (uint32_t i = lo; i < hi; i++) {
            int k = (int)((b->items[i].c[axis] - cb.lo[axis]) / ext * BINS);
            k = k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
            cnt[k]++;
            box_extend(&bb[k], &b->items[i].box);
        }
        for (int split = 1; split < BINS; split++) {
            CsgBox l = box_empty(), r = box_empty();
            uint32_t nl = 0, nr = 0;
            for (int k = 0; k < split; k++) { box_extend(&l, &bb[k]); nl += cnt[k]; }
            for (int k = split; k < BINS; k++) { box_extend(&r, &bb[k]); nr += cnt[k]; }
            if (!nl || !nr)
                continue;
            double cost = 2 * COST_BOX + b->cost_item * (area(&l) * nl + area(&r) * nr) /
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
        box_extend(&n->box, &b->items[i].box);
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
    bvh->nodes = csg_arena_alloc(a, (2 * (size_t)m + 1) * sizeof *bvh->nodes);
    bvh->items = csg_arena_alloc(a, (m ? m : 1) * sizeof *bvh->items);
    if (!bvh->nodes || !bvh->items) {
        csg_mem_free(a->mem, items, isz);
        return NULL;
    }
    if (m) {
        Builder b = {items, bvh->nodes, 1, cost_item, leaf_max};
        build_node(&b, 0, 0, m, 0);
        bvh->nnodes = b.nnodes;
        for (uint32_t i = 0; i < m; i++)
            bvh->items[i] = items[i].kid;
    }
    csg_mem_free(a->mem, items, isz);
    return bvh;
}

static void box_at(const void *ctx, uint32_t i, CsgBox *out)
{
    *out = *((const CsgBox *const *)ctx)[i];
}

Bvh *bvh_build(CsgArena *a, const CsgBox *const *boxes, uint32_t n)
{
    return bvh_build_fn(a, n, box_at, boxes, COST_KID, LEAF_MAX);
}
