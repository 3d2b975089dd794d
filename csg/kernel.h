/* kernel.h - private to csg/: compiled primitives and the CSG tree the ray queries walk. */
#ifndef QCSG_KERNEL_H
#define QCSG_KERNEL_H

#include "csg.h"
#include "tolerance.h"

enum { PRIM_MAX_PLANES = 6 };

/* A ray with what every box and primitive test needs, computed once per query. */
typedef struct KRay {
    CsgRay r;
    double inv[3];   /* 1 / d, per axis (infinite for a zero component) */
    double dd, dlen; /* |d|^2 and |d| */
} KRay;

void kray_init(KRay *k, const CsgRay *r);

/* A primitive in world space: the solid { p : f(p) <= 0 and every h_k(p) <= 0 } where
 * f(p) = [p 1] Q [p 1]' (if has_quadric) and h_k(p) = plane[k] . [p 1].  Every primitive
 * kind (box, sphere, cylinder, cone, paraboloid, hyperboloid, half-space, general quadric)
 * is one of these, so transforms only rewrite Q (M^-T Q M^-1) and the planes (M^-T h). */
struct CsgPrim {
    bool has_quadric;
    double Q[4][4];                    /* symmetric */
    double qnorm;                      /* max |Q[i][j]| over the 3x3 part, for CSG_EPS_LINEAR */
    int nplanes;
    double plane[PRIM_MAX_PLANES][4]; /* unit normals (n, -d): h . [p 1] is a distance */
    bool bounded;                      /* box finite: rays are re-based at its middle */
    unsigned invisible;                /* bit k+1: plane k bounds the solid but is no surface
                                          (an open cylinder's caps); bit 0: the quadric */
    const CsgMaterial *material;       /* innermost material, or NULL */
    CsgBox box;
    double volume;                     /* exact, world units^3; NaN if unbounded */
    uint32_t id;                       /* index in the world, for object-id images */
    const struct Mesh *mesh;           /* a mesh (mesh.h; no quadric, no planes), or NULL */
};

typedef enum { WN_UNION, WN_INTERSECTION, WN_DIFFERENCE, WN_PRIM, WN_MESH } WNodeKind;

/* A bounding volume hierarchy over the kids of a large union: nodes[0] is the root; a node
 * with count > 0 is a leaf holding items[first .. first+count), otherwise its children are
 * nodes[first] and nodes[first+1]. */
typedef struct BvhNode {
    CsgBox box;
    uint32_t first, count;
} BvhNode;
typedef struct Bvh {
    BvhNode *nodes;
    uint32_t *items;   /* kid indices */
    uint32_t nnodes;
    uint32_t *loose;   /* unbounded kids, tested on every ray */
    uint32_t nloose;
} Bvh;

typedef struct WNode WNode;
struct WNode {
    WNodeKind kind;
    uint32_t count;
    WNode **kids;                      /* operations */
    const CsgPrim *prim;               /* WN_PRIM, WN_MESH (prim->mesh) */
    const Bvh *bvh;                    /* WN_UNION with many kids, else NULL */
    CsgBox box;
};

enum { BVH_MIN_KIDS = 8 };  /* unions with fewer kids are scanned in order */

/* ---- bvh.c ------------------------------------------------------------------------------- */

/* Builds a BVH over n boxes with the surface-area heuristic, in arena a; NULL when out of
 * memory. */
Bvh *bvh_build(CsgArena *a, const CsgBox *const *boxes, uint32_t n);
/* The same over n items whose boxes box_of gives, with SAH costs relative to one box test
 * (cost_item: testing one item) and leaves of at most leaf_max items.  Temporary storage is
 * charged to a->mem and freed before returning. */
typedef void (*BvhBoxFn)(const void *ctx, uint32_t i, CsgBox *out);
Bvh *bvh_build_fn(CsgArena *a, uint32_t n, BvhBoxFn box_of, const void *ctx, double cost_item,
                  uint32_t leaf_max);

struct CsgWorld {
    CsgArena arena;
    WNode *root;                       /* a union of the scene's top-level solids, or NULL */
    size_t nprims, capprims;
    CsgPrim **prims;
    struct MeshSurface *surfaces;      /* open meshes and polygons, drawn apart (mesh.h) */
    char msg[256];                     /* an error built at run time (mesh.c) */
    char warning[256];                 /* the first warning (mesh.c), if nwarnings */
    size_t nwarnings;
};

/* ---- prim.c ------------------------------------------------------------------------------ */

/* Fills p from a solid scene node under the world matrix m.  Returns false when the solid is
 * empty (a non-positive size or radius), with p untouched. */
bool prim_from_node(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, const char **err);
/* The intervals of the ray inside p (at most 2), ascending; returns their count.  [t0, t1] is
 * the ray's crossing of p->box, which the caller has already found (any values if the box is
 * unbounded). */
int prim_spans(const CsgPrim *p, const KRay *r, double t0, double t1, CsgInterval out[2]);
bool prim_inside(const CsgPrim *p, const double x[3]);

/* ---- interval.c -------------------------------------------------------------------------- */

/* Combine sorted, disjoint lists a and b into out (room for a->count + b->count + 1 items);
 * returns the count.  out may not alias a or b. */
size_t spans_union(const CsgSpans *a, const CsgSpans *b, CsgInterval *out);
size_t spans_intersection(const CsgSpans *a, const CsgSpans *b, CsgInterval *out);
size_t spans_difference(const CsgSpans *a, const CsgSpans *b, CsgInterval *out);

/* ---- boxes ------------------------------------------------------------------------------- */

CsgBox box_empty(void);
CsgBox box_infinite(void);
bool box_is_empty(const CsgBox *b);
void box_extend(CsgBox *b, const CsgBox *c);
void box_clip(CsgBox *b, const CsgBox *c);
/* Does the line of r meet b?  The parameter range of the crossing goes to t0..t1. */
bool box_hit(const CsgBox *b, const KRay *r, double *t0, double *t1);

#endif
