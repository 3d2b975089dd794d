/* bvh.c - bounding volume hierarchies over the kids of large unions (the scene's top level,
 * loops of thousands of solids) and over the triangles of meshes, built top-down with the
 * surface-area heuristic over binned centroids.  Unbounded kids stay out of the tree and are
 * tested on every ray. */
#include "kernel.h"

#include <math.h>
#include <pthread.h>
#include <string.h>

enum { BINS = 16, LEAF_MAX = 4, ONE_AXIS_ABOVE = 4096 };

/* A tree over at least this many items builds its root's two halves on two threads. */
enum { PARALLEL_ITEMS = 1 << 16 };

/* SAH costs, relative to one box test: evaluating a kid is dearer than testing its box. */
#define COST_BOX 1.0
#define COST_KID 4.0

/* An item's box in single precision, rounded outward so it still holds the item: half the
 * bytes of a double box for the builder's passes over millions of triangles.  (Boxes past
 * the float range become infinite: still holding, only less tight.) */
typedef struct FBox { float lo[3], hi[3]; } FBox;
typedef struct Item { FBox box; uint32_t kid; } Item;

static float down(double x)
{
    float f = (float)x;
    return (double)f > x ? nextafterf(f, -(float)INFINITY) : f;
}

static float up(double x)
{
    float f = (float)x;
    return (double)f < x ? nextafterf(f, (float)INFINITY) : f;
}

/* Twice the centroid of an item's box along axis k: all the builder compares. */
static inline double cen(const Item *it, int k)
{
    return (double)it->box.lo[k] + (double)it->box.hi[k];
}

static inline void grow_item(CsgBox *b, const FBox *c)
{
    for (int i = 0; i < 3; i++) {
        b->lo[i] = (double)c->lo[i] < b->lo[i] ? (double)c->lo[i] : b->lo[i];
        b->hi[i] = (double)c->hi[i] > b->hi[i] ? (double)c->hi[i] : b->hi[i];
    }
}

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

/* The bounds of a run of items: the union of their boxes, and of their (doubled) centroids. */
typedef struct Bounds { CsgBox box, cbox; } Bounds;

static inline void bounds_add(Bounds *bd, const Item *it)
{
    grow_item(&bd->box, &it->box);
    for (int k = 0; k < 3; k++) {
        double c = cen(it, k);
        bd->cbox.lo[k] = c < bd->cbox.lo[k] ? c : bd->cbox.lo[k];
        bd->cbox.hi[k] = c > bd->cbox.hi[k] ? c : bd->cbox.hi[k];
    }
}

static Bounds bounds_of(const Builder *b, uint32_t lo, uint32_t hi)
{
    Bounds bd = {box_empty(), box_empty()};
    for (uint32_t i = lo; i < hi; i++)
        bounds_add(&bd, &b->items[i]);
    return bd;
}

/* A chosen split: items whose centroid falls in a bin below `bin` along `axis` go left.  The
 * partition computes the bin exactly as the binning did, so the sides' bounds, gathered from
 * the bins, are exactly those of the items that go to each side. */
typedef struct Split {
    int axis, bin;
    double base, scale;
    Bounds l, r;
} Split;

static int bin_of(double c, double base, double scale)
{
    int k = (int)((c - base) * scale);
    return k < 0 ? 0 : k >= BINS ? BINS - 1 : k;
}

static void bounds_join(Bounds *a, const Bounds *c)
{
    grow(&a->box, &c->box);
    grow(&a->cbox, &c->cbox);
}

/* Finds the best binned split of items[lo..hi) with bounds nb; false if a leaf is cheaper. */
static bool best_split(const Builder *b, uint32_t lo, uint32_t hi, const Bounds *nb, Split *out)
{
    const CsgBox *cb = &nb->cbox;
    double best = b->cost_item * (hi - lo);  /* the cost of a leaf, relative to the parent area */
    bool found = false;
    double parea = area(&nb->box);
    /* a large node bins only along its centroids' longest axis: a third of the work, and on
     * meshes (where nodes are large) nearly the same tree */
    int widest = 0;
    for (int k = 1; k < 3; k++)
        if (cb->hi[k] - cb->lo[k] > cb->hi[widest] - cb->lo[widest])
            widest = k;
    bool one_axis = hi - lo > ONE_AXIS_ABOVE;
    for (int axis = 0; axis < 3; axis++) {
        double ext = cb->hi[axis] - cb->lo[axis];
        if (!(ext > 0) || (one_axis && axis != widest))
            continue;
        Bounds bins[BINS], right[BINS];
        uint32_t cnt[BINS] = {0}, rcnt[BINS];
        for (int k = 0; k < BINS; k++)
            bins[k].box = bins[k].cbox = box_empty();
        double scale = BINS / ext;
        for (uint32_t i = lo; i < hi; i++) {
            int k = bin_of(cen(&b->items[i], axis), cb->lo[axis], scale);
            cnt[k]++;
            bounds_add(&bins[k], &b->items[i]);
        }
        /* the bounds and counts right of every split, swept once from the right */
        Bounds r = {box_empty(), box_empty()}, l = r;
        uint32_t nr = 0, nl = 0;
        for (int k = BINS - 1; k > 0; k--) {
            bounds_join(&r, &bins[k]);
            nr += cnt[k];
            right[k] = r;
            rcnt[k] = nr;
        }
        for (int split = 1; split < BINS; split++) {
            bounds_join(&l, &bins[split - 1]);
            nl += cnt[split - 1];
            if (!nl || !rcnt[split])
                continue;
            double cost = 2 * COST_BOX + b->cost_item * (area(&l.box) * nl +
                                                         area(&right[split].box) * rcnt[split]) /
                                             (parea > 0 ? parea : 1.0);
            if (cost < best) {
                best = cost;
                *out = (Split){axis, split, cb->lo[axis], scale, l, right[split]};
                found = true;
            }
        }
    }
    return found;
}

/* Past this depth splits are medians, so traversal stacks stay small (BVH_STACK in worldray.c). */
enum { SAH_DEPTH = 40 };

static bool build_halves(Builder *b, uint32_t left, uint32_t lo, uint32_t mid, uint32_t hi,
                         const Bounds *lb, const Bounds *rb);

static void build_node(Builder *b, uint32_t node, uint32_t lo, uint32_t hi, int depth,
                       const Bounds *nb)
{
    BvhNode *n = &b->nodes[node];
    for (int k = 0; k < 3; k++) {
        n->bb[k] = nb->box.lo[k];
        n->bb[3 + k] = nb->box.hi[k];
    }
    Split sp;
    bool split = hi - lo > b->leaf_max && depth < SAH_DEPTH && best_split(b, lo, hi, nb, &sp);
    if (!split && hi - lo <= b->leaf_max) {
        n->first = lo;
        n->count = hi - lo;
        return;
    }
    uint32_t mid = lo;
    if (split) {
        for (uint32_t i = lo; i < hi; i++)
            if (bin_of(cen(&b->items[i], sp.axis), sp.base, sp.scale) < sp.bin) {
                Item t = b->items[i];
                b->items[i] = b->items[mid];
                b->items[mid++] = t;
            }
    }
    Bounds lb, rb;
    if (split && mid > lo && mid < hi) {
        lb = sp.l;
        rb = sp.r;
    } else {  /* too deep, or no useful split (all centroids equal): halve anyway */
        mid = lo + (hi - lo) / 2;
        lb = bounds_of(b, lo, mid);
        rb = bounds_of(b, mid, hi);
    }
    uint32_t left = b->nnodes;
    b->nnodes += 2;
    n->first = left;
    n->count = 0;
    if (depth == 0 && hi - lo >= PARALLEL_ITEMS && build_halves(b, left, lo, mid, hi, &lb, &rb))
        return;
    build_node(b, left, lo, mid, depth + 1, &lb);
    build_node(b, left + 1, mid, hi, depth + 1, &rb);
}

typedef struct Half {
    Builder b;
    uint32_t node, lo, hi;
    Bounds bounds;
} Half;

static void *build_half(void *arg)
{
    Half *h = arg;
    build_node(&h->b, h->node, h->lo, h->hi, 1, &h->bounds);
    return NULL;
}

/* The root's two subtrees built at once, the right one on a second thread: a mesh of a
 * million triangles spends most of its build here.  The subtrees own disjoint runs of items
 * and of nodes (a subtree of k items has at most 2k - 1 nodes, its root already placed), so
 * the tree is the same as a serial build's, node numbering aside.  False when no thread
 * could be started: the caller builds both serially. */
static bool build_halves(Builder *b, uint32_t left, uint32_t lo, uint32_t mid, uint32_t hi,
                         const Bounds *lb, const Bounds *rb)
{
    uint32_t rbase = left + 2 + 2 * (mid - lo);  /* after the left subtree's room */
    Half right = {{b->items, b->nodes, rbase, b->cost_item, b->leaf_max}, left + 1, mid, hi,
                  *rb};
    pthread_t th;
    if (pthread_create(&th, NULL, build_half, &right) != 0)
        return false;
    build_node(b, left, lo, mid, 1, lb);
    pthread_join(th, NULL);
    memset(b->nodes + b->nnodes, 0, (rbase - b->nnodes) * sizeof *b->nodes);  /* the gap */
    b->nnodes = right.b.nnodes;
    return true;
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
        for (int k = 0; k < 3; k++) {
            items[m].box.lo[k] = down(bx.lo[k]);
            items[m].box.hi[k] = up(bx.hi[k]);
        }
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
        Bounds all = bounds_of(&b, 0, m);
        build_node(&b, 0, 0, m, 0, &all);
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

/* ---- the 4-wide form ----------------------------------------------------------------- */

typedef struct Widen {
    const BvhNode *bin;
    Bvh4Node *out;
    uint32_t n;
} Widen;

static double node_area(const BvhNode *b)
{
    CsgBox x = {{b->bb[0], b->bb[1], b->bb[2]}, {b->bb[3], b->bb[4], b->bb[5]}};
    return area(&x);
}

/* The axis binary node c splits along: the one its children's centres differ most on (the
 * left child holds the lower centroids). */
static int split_axis(const BvhNode *bin, uint32_t c)
{
    const double *l = bin[bin[c].first].bb, *r = bin[bin[c].first + 1].bb;
    int best = 0;
    double bd = -1;
    for (int k = 0; k < 3; k++) {
        double d = fabs((r[k] + r[3 + k]) - (l[k] + l[3 + k]));
        if (d > bd) {
            bd = d;
            best = k;
        }
    }
    return best;
}

/* Appends to *ord (2 bits a slot, from the lowest) the slots of kids[0..nk) under binary node
 * c, near first for a ray in octant oct (bit i: negative along axis i). */
static void near_order(const BvhNode *bin, uint32_t c, const uint32_t *kids, uint32_t nk,
                       unsigned oct, unsigned *ord, int *len)
{
    for (uint32_t k = 0; k < nk; k++)
        if (kids[k] == c) {
            *ord |= k << (2 * (*len)++);
            return;
        }
    bool neg = oct >> split_axis(bin, c) & 1;
    near_order(bin, bin[c].first + neg, kids, nk, oct, ord, len);
    near_order(bin, bin[c].first + !neg, kids, nk, oct, ord, len);
}

/* Wide node w takes binary node b's place: its children, then repeatedly the two children
 * of its largest inner child in place of that child (the one a ray is likeliest to open),
 * up to four, kept in the binary tree's left-to-right order. */
static void widen(Widen *wd, uint32_t b, uint32_t w)
{
    const BvhNode *bin = wd->bin;
    uint32_t kids[4] = {bin[b].first, bin[b].first + 1};
    uint32_t nk = bin[b].count ? 1 : 2;
    if (bin[b].count)
        kids[0] = b;  /* a root that is a leaf: one child, itself */
    while (nk < 4) {
        int best = -1;
        double ba = -1;
        for (uint32_t k = 0; k < nk; k++)
            if (bin[kids[k]].count == 0 && node_area(&bin[kids[k]]) > ba) {
                ba = node_area(&bin[kids[k]]);
                best = (int)k;
            }
        if (best < 0)
            break;
        uint32_t c = kids[best];
        for (uint32_t k = nk; k > (uint32_t)best + 1; k--)
            kids[k] = kids[k - 1];
        kids[best] = bin[c].first;
        kids[best + 1] = bin[c].first + 1;
        nk++;
    }
    Bvh4Node *o = &wd->out[w];
    o->n = (uint8_t)nk;
    for (uint32_t k = 0; k < 4; k++) {
        for (int f = 0; f < 6; f++)
            o->bb[f][k] = k < nk ? bin[kids[k]].bb[f] : f < 3 ? CSG_INF : -CSG_INF;
        o->ref[k] = 0;
        if (k < nk && bin[kids[k]].count)
            o->ref[k] = bin[kids[k]].first | (uint64_t)bin[kids[k]].count << 32;
        else if (k < nk)
            o->ref[k] = wd->n++;
    }
    for (unsigned oct = 0; oct < 8; oct++) {
        unsigned ord = 0;
        int len = 0;
        near_order(bin, b, kids, nk, oct, &ord, &len);
        for (uint32_t k = nk; k < 4; k++)  /* the unused slots last */
            ord |= k << (2 * len++);
        o->ord[oct] = (uint8_t)ord;
    }
    for (uint32_t k = 0; k < nk; k++)
        if (!bvh4_count(o->ref[k]))
            widen(wd, kids[k], bvh4_index(o->ref[k]));
}

/* Collapses bvh's binary tree into its 4-wide form, in arena a; -1 when out of memory. */
static int bvh_widen(CsgArena *a, Bvh *bvh)
{
    bvh->wide = NULL;
    bvh->nwide = 0;
    if (!bvh->nnodes)
        return 0;
    /* every wide node but a leaf root stands for a distinct inner binary node */
    size_t align = _Alignof(Bvh4Node);
    char *raw = csg_arena_alloc(a, (bvh->nnodes / 2 + 1) * sizeof(Bvh4Node) + align - 1);
    if (!raw)
        return -1;
    Bvh4Node *out = (Bvh4Node *)(raw + (align - (uintptr_t)raw % align) % align);
    Widen wd = {bvh->nodes, out, 1};
    widen(&wd, 0, 0);
    bvh->wide = out;
    bvh->nwide = wd.n;
    return 0;
}

static void box_at(const void *ctx, uint32_t i, CsgBox *out)
{
    *out = *((const CsgBox *const *)ctx)[i];
}

Bvh *bvh_build(CsgArena *a, const CsgBox *const *boxes, uint32_t n)
{
    Bvh *bvh = bvh_build_fn(a, n, box_at, boxes, COST_KID, LEAF_MAX);
    return bvh && !bvh_widen(a, bvh) ? bvh : NULL;
}
