/* kernel.h - private to csg/: compiled primitives and the CSG tree the ray queries walk. */
#ifndef QCSG_KERNEL_H
#define QCSG_KERNEL_H

#include "csg.h"
#include "tolerance.h"

#include <float.h>
#include <math.h>
#ifdef __SSE2__
#include <emmintrin.h>  /* x86-64 baseline: bvh4_hit's two-lane doubles */
#endif
/* KERNEL_AVX: bvh4_hit_avx and the walks compiled for AVX as well, chosen at run time
 * (kernel_avx); the build itself stays x86-64 baseline. */
#if defined(__x86_64__) && defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__)) \
    && !defined(QCSG_NO_AVX)
#define KERNEL_AVX 1
#include <immintrin.h>
#else
#define KERNEL_AVX 0
#endif

enum { PRIM_MAX_PLANES = 6 };

/* A ray with what every box and primitive test needs, computed once per query. */
typedef struct KRay {
    CsgRay r;
    double inv[3];   /* 1 / d, per axis (infinite for a zero component) */
    double dd, dlen; /* |d|^2 and |d| */
    double idd, idlen; /* 1 / |d|^2 and 1 / |d| */
    bool axial;      /* some component of d is zero: box tests take the careful path */
    bool neg[3];     /* d[i] < 0: a box's near face on axis i is its hi face */
    uint32_t near[3], far[3]; /* the same as indices into a BvhNode's bb: i or 3 + i (not
                                char-sized: a char type aliases every store) */
    double wlo, whi; /* the query's window: an interval wholly outside it cannot change the
                        answer (a first hit past wlo, a shadow between wlo and whi), so it is
                        dropped as soon as it is found; infinite for a full list */
} KRay;

/* Fills k from r and its numbers (inv = 1 / d per axis, dd = |d|^2 summed in axis order,
 * dlen = sqrt(dd), idd = 1 / dd, idlen = 1 / dlen; oct bit i: inv[i] < 0; axial: some
 * inv[i] infinite) with an unbounded window. */
static inline void kray_fill(KRay *k, const CsgRay *r, const double inv[3], double dd,
                             double dlen, double idd, double idlen, unsigned oct, bool axial)
{
    k->r = *r;
    for (int i = 0; i < 3; i++)
        k->inv[i] = inv[i];
    k->dd = dd;
    k->dlen = dlen;
    k->idd = idd;
    k->idlen = idlen;
    /* the near and far faces by octant, from a table: fewer instructions than choosing each */
    static const uint32_t face[8][6] = {
        {0, 1, 2, 3, 4, 5}, {3, 1, 2, 0, 4, 5}, {0, 4, 2, 3, 1, 5}, {3, 4, 2, 0, 1, 5},
        {0, 1, 5, 3, 4, 2}, {3, 1, 5, 0, 4, 2}, {0, 4, 5, 3, 1, 2}, {3, 4, 5, 0, 1, 2},
    };
    const uint32_t *f = face[oct];
    for (int i = 0; i < 3; i++) {
        k->neg[i] = oct >> i & 1;
        k->near[i] = f[i];
        k->far[i] = f[3 + i];
    }
    k->wlo = -CSG_INF;
    k->whi = CSG_INF;
    k->axial = axial;
}

/* Fills k from r with an unbounded window.  Inline: every camera and shadow ray pays it, and
 * its callers overwrite the window at once (dead stores the compiler can then drop). */
static inline void kray_init(KRay *k, const CsgRay *r)
{
    double inv[3];
    for (int i = 0; i < 3; i++)
        inv[i] = 1.0 / r->d[i];
    double dd = r->d[0] * r->d[0] + r->d[1] * r->d[1] + r->d[2] * r->d[2];
    double dlen = sqrt(dd);
    unsigned oct = (unsigned)(inv[0] < 0) | (unsigned)(inv[1] < 0) << 1 |
                   (unsigned)(inv[2] < 0) << 2;
    bool axial = isinf(inv[0]) || isinf(inv[1]) || isinf(inv[2]);  /* d tiny or 0 */
    kray_fill(k, r, inv, dd, dlen, 1.0 / dd, 1.0 / dlen, oct, axial);
}

/* A primitive in world space: the solid { p : f(p) <= 0 and every h_k(p) <= 0 } where
 * f(p) = [p 1] Q [p 1]' (if has_quadric) and h_k(p) = plane[k] . [p 1].  Every primitive
 * kind (box, sphere, cylinder, cone, paraboloid, hyperboloid, half-space, general quadric)
 * is one of these, so transforms only rewrite Q (M^-T Q M^-1) and the planes (M^-T h). */
/* How a primitive's intervals are found: every kind is also a full clipped quadric (Q,
 * planes), which normals and bounds use; the fast kinds answer ray queries from a few
 * numbers instead.  A sphere under a similarity transform stays a sphere; a box whose faces
 * are the world's axis planes is a slab test; a quadric with no cross terms between axis
 * planes (a cylinder or cone standing along an axis) skips the general form's products. */
/* A box whose transform POV-Ray keeps as a matrix (anything but a translation) is tested
 * as POV-Ray tests it, PK_TBOX: the ray taken into the box's own frame by POV-Ray's inverse
 * of that matrix, the slab test there, the normals transformed as it transforms them
 * (prim_pov_box), so that rays through its edges and its shading agree with POV-Ray's. */
typedef enum PrimKind { PK_GENERIC, PK_SPHERE, PK_BOX, PK_AXIS, PK_TBOX } PrimKind;

/* PK_TBOX's numbers (POV-Ray's layout: row vectors, p' = p M, row 3 the translation). */
typedef struct PovBox {
    double inv[4][4];      /* POV-Ray's inverse of the matrix (its MInvers) */
    double lo[3], hi[3];   /* the corners in the box's own frame */
    double normal[6][3];   /* plane k's outward normal as POV-Ray transforms it (the inverse
                              transpose), not yet normalised */
} PovBox;

/* A cylinder or cone as POV-Ray holds it (its cone object, from the export's
 * `cylinder { <0, 0, z0>, <0, 0, z1>, r }` or `cone { <0, 0, z0>, r1, <0, 0, z1>, r2 }` and
 * transform): the inverse of its Trans, the map from its canonical frame to the world, in
 * POV-Ray's layout and composed as POV-Ray composes it (prim_pov_cyl, prim_pov_cone).  The
 * canonical cylinder has radius 1 and z from 0 to 1; the canonical cone is x^2 + y^2 = z^2
 * with z from dist to 1, its bigger end at z = 1.  A ray that meets the side so nearly
 * tangentially that rounding decides hit or miss, that passes through a rim, or that POV-Ray
 * may take as parallel (to a cylinder's axis, to a cone's side), is decided there as POV-Ray
 * decides it (pov_cyl_span); every other ray keeps the world-space test, whose answer
 * POV-Ray's cannot differ from. */
typedef struct PovCyl {
    double inv[4][4];
    bool cone;     /* a cone (the canonical cone above), else a cylinder */
    double dist;   /* a cone's smaller end, z = dist in the canonical frame */
    uint8_t sf[2]; /* the surfaces (plane + 1) of the canonical ends z = 1 and z = dist (or
                      0): 1 and 2, or 2 and 1 where the export's second end is the bigger */
    double w;      /* the band's constant part (pov_cyl_band): qnorm (2 ext)^2 + |Q33|, at
                      least the size of the constant term's terms from an origin moved into
                      the box (|o| <= ext) */
    double par;    /* a below par |d|^2 may be POV-Ray's "parallel to the axis" */
    double ext;    /* |centre| + half the box's diagonal: the solid's size from the origin */
    double cap[2][3];  /* plane k's normal as POV-Ray makes it (MTransNormal of its cap's
                          canonical normal), not yet normalised */
    float obb[6];  /* POV-Ray's bounding box of the object (Cone::Compute_BBox through its
                      Trans, in single precision): lower corner, lengths */
} PovCyl;

struct CsgPrim {
    PrimKind kind;
    double center[3], r2;              /* PK_SPHERE: world centre and squared radius */
    uint8_t face[3][2];                /* PK_BOX, PK_TBOX: surface (plane + 1) of each axis's
                                          lo, hi face; PK_BOX's box is `box`, PK_TBOX's is
                                          pbox's in its own frame */
    const PovBox *pbox;                /* PK_TBOX */
    const PovCyl *pcyl;                /* a capped cylinder of the export (NULL otherwise) */
    bool touch_in;                     /* PK_BOX, PK_TBOX: a ray that only touches an edge
                                          meets the face it enters by, not the one it leaves
                                          by (mark_touch in world.c) */
    bool pov_obb;                      /* a cylinder or cone (pcyl) that is an object of
                                          POV-Ray's top level: first tested against its
                                          single-precision bounding box as POV-Ray's
                                          Intersect_BBox tests it (csg_world_pov_bounding) */
    bool pov_root;                     /* a cylinder or cone that is a root of the scene
                                          on its own */
    bool has_pob;                      /* pob holds POV-Ray's bounding box of the solid */
    float pob[6];                      /* a box's, sphere's, cylinder's or cone's bounding box
                                          as POV-Ray makes it (lower corner, lengths, in
                                          single precision), for its CSG's (world.c) */
    bool pov_bb;                       /* PK_BOX where POV-Ray would first test the box's
                                          own bounding box (a top-level object, or what
                                          bounds one): pbb, lower corner then size, as
                                          POV-Ray keeps them, in floats */
    float pbb[6];
    uint8_t pax[PRIM_MAX_PLANES];      /* PK_AXIS: the axis plane k is normal to */
    double pc[PRIM_MAX_PLANES];        /* PK_AXIS: plane k is x[pax[k]] = pc[k] */
    bool slab;                         /* PK_AXIS: just planes 0 and 1, on one axis, facing
                                          apart (a capped cylinder or cone) */
    double bb[6];                      /* PK_AXIS: box as lo x, y, z, hi x, y, z, indexed by
                                          KRay.near and far (prim_axis_query) */
    bool has_quadric;
    double Q[4][4];                    /* symmetric */
    double qnorm;                      /* max |Q[i][j]| over the 3x3 part, for CSG_EPS_LINEAR */
    double lin_eps;                    /* CSG_EPS_LINEAR * qnorm, computed once */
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
    double bb[6];      /* the node's box: lo x, y, z then hi x, y, z (see KRay.near, far) */
    uint32_t first, count;
} BvhNode;
/* A sphere kid's numbers copied into the BVH in item order, so a leaf tests its spheres
 * without following pointers to the kids (r2 is NaN for a kid that is not a sphere). */
typedef struct BvhSphere { double c[3], r2; } BvhSphere;
/* The binary tree collapsed to four children per node (bvh_widen), which the union queries
 * walk: a ray tests a node's four boxes at once (bvh4_hit) instead of one box per node.  The
 * boxes are the binary tree's own, in double and laid out by face then child, so
 * bb[KRay.near[i]] holds the four near faces on axis i.  Child k is ref[k]: its low 32 bits
 * are the first item of a leaf of ref >> 32 items (bvh4_count), or the wide node's index
 * when that count is 0.  Slots n..3 are unused; their boxes are empty (lo +inf, hi -inf),
 * which the AVX, SSE2 and plain slab tests miss, and the axial test skips them. */
typedef struct Bvh4Node {
    _Alignas(64) double bb[6][4]; /* on a cache line boundary, so no row of four straddles
                                     two lines (the AVX test loads each in one) */
    uint64_t ref[4];
    uint8_t ord[8];    /* per ray octant (Bvh4Ray.oct): the child slots near first, 2 bits
                          each from the lowest (the binary tree's near-first order) */
    uint8_t n;         /* children in use, 1..4 */
} Bvh4Node;

static inline uint32_t bvh4_index(uint64_t ref) { return (uint32_t)ref; }
static inline uint32_t bvh4_count(uint64_t ref) { return (uint32_t)(ref >> 32); }
typedef struct Bvh {
    BvhNode *nodes;
    uint32_t *items;   /* kid indices */
    BvhSphere *sph;    /* per item; filled by the owner of the kids (world.c) */
    uint32_t nnodes;
    uint32_t *loose;   /* unbounded kids, tested on every ray */
    uint32_t nloose;
    Bvh4Node *wide;    /* the 4-wide form (bvh_build only; NULL from bvh_build_fn) */
    uint32_t nwide;    /* 0 when no item is bounded */
} Bvh;

/* The warnings of one kind (world_warn): the first one's text and node, and how many. */
enum { WORLD_WARN_KINDS = 4 };
typedef struct WorldWarning {
    const char *fmt;
    char text[256];
    const CsgNode *at;
    size_t count;
} WorldWarning;

typedef struct WNode WNode;
struct WNode {
    WNodeKind kind;
    uint32_t count;
    WNode **kids;                      /* operations */
    const CsgPrim *prim;               /* WN_PRIM, WN_MESH (prim->mesh) */
    const Bvh *bvh;                    /* WN_UNION with many kids, else NULL */
    bool flat;                         /* an operation evaluated in stack lists (worldray.c) */
    bool pov_root;                     /* an operation that is a root of the scene */
    const float *obb;                  /* a top-level operation that is one of POV-Ray's
                                          objects: its single-precision bounding box, which
                                          POV-Ray tests first (prim_pov_object_bbox) */
    uint8_t nspans;                    /* if flat: the most intervals its list can hold */
    CsgBox box;
};

enum { BVH_MIN_KIDS = 8 };  /* unions with fewer kids are scanned in order */
enum { FLAT_SPANS = 16 };   /* flat operations: lists of at most this many intervals */

/* The line of r inside the sphere |p - c|^2 <= r2: from the point f of the line closest to
 * c, the half chord is sqrt(r2 - |f|^2).  Measuring from f rather than expanding
 * |o + t d - c|^2 = r2 keeps far rays exact (the squared distance to the sphere never
 * enters).  False for a miss or a tangent touch (no volume). */
static inline bool sphere_roots(const double c[3], double r2, const KRay *kr, double *t0,
                                double *t1)
{
    const double *o = kr->r.o, *d = kr->r.d;
    double oc[3] = {o[0] - c[0], o[1] - c[1], o[2] - c[2]};
    double tc = -(oc[0] * d[0] + oc[1] * d[1] + oc[2] * d[2]) * kr->idd;
    double f[3] = {oc[0] + tc * d[0], oc[1] + tc * d[1], oc[2] + tc * d[2]};
    double h2 = r2 - (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    if (!(h2 > 0))
        return false;
    double h = sqrt(h2) * kr->idlen;
    *t0 = tc - h;
    *t1 = tc + h;
    return true;
}

/* Room for need intervals in the scratch (worldray.c): -1 when out of memory.  Lists are kept
 * as offsets, so growing (the rare path) does not invalidate them. */
int scratch_grow(CsgScratch *s, size_t need);
static inline int scratch_room(CsgScratch *s, size_t need)
{
    return need <= s->cap ? 0 : scratch_grow(s, need);
}

/* ---- bvh.c ------------------------------------------------------------------------------- */

/* Builds a BVH over n boxes with the surface-area heuristic, in arena a, and its 4-wide form
 * (Bvh.wide); NULL when out of memory. */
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
    WNode *view_root;                  /* what camera rays merge: root, or root's solids less
                                          the apart ones (NULL if none is left) */
    WNode **apart;                     /* top-level solids with a hidden surface (an open
                                          cylinder's caps): camera rays test each alone */
    size_t napart;
    size_t nprims, capprims;
    CsgPrim **prims;
    struct MeshSurface *surfaces;      /* open meshes and polygons, drawn apart (mesh.h) */
    char msg[256];                     /* an error built at run time (mesh.c) */
    WorldWarning warnings[WORLD_WARN_KINDS]; /* by kind, in the order they first came */
    size_t nkinds;
    const CsgNode *error_at;           /* the node the build's error (msg) is about */
};

/* Counts a warning of the world's build under its kind (fmt: each call site's own); the
 * first of each kind is kept (text and the node it is about), for csg_world_warning. */
void world_warn(CsgWorld *w, const CsgNode *at, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* x rounded to a float as the hardware does, to an infinity past the range (a C cast there
 * is undefined) */
static inline float round_float(double x)
{
    if (fabs(x) > (double)FLT_MAX)
        return x > 0 ? INFINITY : -INFINITY;
    return (float)x;
}

/* ---- prim.c ------------------------------------------------------------------------------ */

/* Fills p from a solid scene node under the world matrix m.  Returns false when the solid is
 * empty (a non-positive size or radius), with p untouched. */
bool prim_from_node(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, const char **err);
/* The inverse of affine matrix m into inv; false if singular. */
bool prim_affine_inverse(const CsgMat4 *m, double inv[4][4]);
/* The intervals of the ray inside p (at most 2), ascending; returns their count.  [t0, t1] is
 * the ray's crossing of p->box, which the caller has already found (any values if the box is
 * unbounded). */
int prim_spans(const CsgPrim *p, const KRay *r, double t0, double t1, CsgInterval out[2]);
/* A bare quadric's intervals on the line o + t d (d from kr) by one form of the test, for
 * the tests and the benchmark: 0 plain C, 1 AVX (-1 where this build or CPU lacks it).
 * prim_spans takes the fastest form the CPU has; both give the same bits. */
int prim_quadric_form(int form, const CsgPrim *p, const double o[3], const KRay *kr,
                      CsgInterval out[2]);
/* As prim_spans, testing p's box first where that is cheaper than the primitive (counted in
 * st->box_tests). */
int prim_query(const CsgPrim *p, const KRay *r, CsgStats *st, CsgInterval out[2]);
/* prim_query for a bounded PK_AXIS primitive (the caller has checked the kind). */
int prim_axis_query(const CsgPrim *p, const KRay *r, CsgStats *st, CsgInterval out[2]);
/* prim_query with its commonest kinds dispatched where it is called (flat operations,
 * eval_prim): a sphere's roots inline, a bounded PK_AXIS primitive straight to
 * prim_axis_query, the rest through prim_query.  The same intervals and counts. */
static inline int prim_query_inline(const CsgPrim *p, const KRay *r, CsgStats *st,
                                    CsgInterval out[2])
{
    if (p->kind == PK_SPHERE) {
        st->prim_tests++;
        double t0, t1;
        if (!sphere_roots(p->center, p->r2, r, &t0, &t1))
            return 0;
        out[0].in = (CsgEnd){t0, p, 0, 0, 0};
        out[0].out = (CsgEnd){t1, p, 0, 0, 0};
        return 1;
    }
    if (p->kind == PK_AXIS && p->bounded)
        return prim_axis_query(p, r, st, out);
    return prim_query(p, r, st, out);
}
bool prim_inside(const CsgPrim *p, const double x[3]);
/* ---- povframe.c: primitives as POV-Ray holds them ------------------------------------------ */

/* Marks a PK_BOX or PK_TBOX primitive as bounding a POV-Ray top-level object
 * (CsgPrim.pov_bb). */
void prim_mark_pov_bbox(CsgPrim *p);
/* Makes p, the cube n under m (not a translation), PK_TBOX with its numbers in *b, which
 * must live as long as p. */
void prim_pov_box(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, PovBox *b);
/* Fills c for a capped cylinder (r1 = r2, finite h) under world matrix m and points p at it. */
void prim_pov_cyl(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, PovCyl *c);
/* The same for a cone (r1 != r2); false, p untouched, where POV-Ray would take it as a
 * cylinder (radii within EPSILON) and the world test stays. */
bool prim_pov_cone(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, PovCyl *c);
/* POV-Ray's bounding box of solid n under m into p->pob where it knows it (a box, a sphere
 * written as one with a translation, a cylinder or cone after prim_pov_cyl/prim_pov_cone). */
void prim_pov_bounds(const CsgNode *n, const CsgMat4 *m, CsgPrim *p);
/* Does the ray pass POV-Ray's single-precision test of an object's bounding box obb
 * (Intersect_BBox)? */
bool prim_pov_object_bbox(const float obb[6], const KRay *kr);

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
bool box_finite(const CsgBox *b);  /* every face finite */
void box_extend(CsgBox *b, const CsgBox *c);
void box_clip(CsgBox *b, const CsgBox *c);
/* Does the line of r meet b?  The parameter range of the crossing goes to t0..t1.
 * box_hit_axial is the path for a ray with a zero direction component (interval.c). */
bool box_hit_axial(const CsgBox *b, const KRay *r, double *t0, double *t1);
static inline bool box_hit(const CsgBox *b, const KRay *r, double *t0, double *t1)
{
    if (r->axial)
        return box_hit_axial(b, r, t0, t1);
    /* the slab test, choosing each axis's near and far face by the sign of d (no NaN can
     * arise: every inverse component is finite) */
    const double *o = r->r.o, *inv = r->inv;
    /* both faces' parameters, then the choice: the same products as choosing the faces first,
     * and no branch on each sign */
    double a0 = (b->lo[0] - o[0]) * inv[0], c0 = (b->hi[0] - o[0]) * inv[0];
    double a1 = (b->lo[1] - o[1]) * inv[1], c1 = (b->hi[1] - o[1]) * inv[1];
    double a2 = (b->lo[2] - o[2]) * inv[2], c2 = (b->hi[2] - o[2]) * inv[2];
    double n0 = r->neg[0] ? c0 : a0, f0 = r->neg[0] ? a0 : c0;
    double n1 = r->neg[1] ? c1 : a1, f1 = r->neg[1] ? a1 : c1;
    double n2 = r->neg[2] ? c2 : a2, f2 = r->neg[2] ? a2 : c2;
    double lo = n0 > n1 ? n0 : n1, hi = f0 < f1 ? f0 : f1;
    lo = n2 > lo ? n2 : lo;
    hi = f2 < hi ? f2 : hi;
    *t0 = lo;
    *t1 = hi;
    return lo <= hi;
}

/* The slab test of a box laid out as lo x, y, z, hi x, y, z, its faces indexed by the ray's
 * near and far tables (no branch on the signs), for a ray with no zero direction component:
 * the inner loop of the binary traversals and the axis primitives' box test, so it is
 * written out for the three axes.  The same faces and arithmetic as box_hit. */
static inline bool bb_hit(const double bb[6], const KRay *r, double *t0, double *t1)
{
    const double *o = r->r.o, *inv = r->inv;
    double n0 = (bb[r->near[0]] - o[0]) * inv[0], f0 = (bb[r->far[0]] - o[0]) * inv[0];
    double n1 = (bb[r->near[1]] - o[1]) * inv[1], f1 = (bb[r->far[1]] - o[1]) * inv[1];
    double n2 = (bb[r->near[2]] - o[2]) * inv[2], f2 = (bb[r->far[2]] - o[2]) * inv[2];
    double lo = n0 > n1 ? n0 : n1, hi = f0 < f1 ? f0 : f1;
    lo = n2 > lo ? n2 : lo;
    hi = f2 < hi ? f2 : hi;
    *t0 = lo;
    *t1 = hi;
    return lo <= hi;
}

/* box_hit for a binary BVH node. */
static inline bool bvh_node_hit(const BvhNode *n, const KRay *r, double *t0, double *t1)
{
    const double *bb = n->bb;
    if (r->axial) {
        CsgBox b = {{bb[0], bb[1], bb[2]}, {bb[3], bb[4], bb[5]}};
        return box_hit_axial(&b, r, t0, t1);
    }
    return bb_hit(bb, r, t0, t1);
}

/* A ray as the wide traversal wants it, set up once per walk (bvh4_ray): the origin and
 * inverse direction in registers (stores to the traversal's stack could otherwise alias a
 * KRay's doubles and force reloads at every node), and the octant of the direction. */
typedef struct Bvh4Ray {
#ifdef __SSE2__
    __m128d o[3], inv[3];
#else
    double o[3], inv[3];
#endif
    const KRay *r;
    uint32_t near[3], far[3];
    unsigned oct;      /* bit i: d[i] < 0; selects Bvh4Node.ord */
} Bvh4Ray;

static inline Bvh4Ray bvh4_ray(const KRay *r)
{
    Bvh4Ray w;
    for (int i = 0; i < 3; i++) {
#ifdef __SSE2__
        w.o[i] = _mm_set1_pd(r->r.o[i]);
        w.inv[i] = _mm_set1_pd(r->inv[i]);
#else
        w.o[i] = r->r.o[i];
        w.inv[i] = r->inv[i];
#endif
        w.near[i] = r->near[i];
        w.far[i] = r->far[i];
    }
    w.r = r;
    w.oct = (unsigned)r->neg[0] | (unsigned)r->neg[1] << 1 | (unsigned)r->neg[2] << 2;
    return w;
}

#ifdef __SSE2__
/* (face - o) * inv for two children's faces at f. */
static inline __m128d slab2(const double *f, __m128d o, __m128d inv)
{
    return _mm_mul_pd(_mm_sub_pd(_mm_loadu_pd(f), o), inv);
}
#endif

#if defined(__GNUC__) || defined(__clang__)
#define KERNEL_INLINE static inline __attribute__((always_inline))
#else
#define KERNEL_INLINE static inline
#endif

#ifdef __SSE2__
/* bvh4_hit for children h and h + 1: bits 0 and 1. */
KERNEL_INLINE unsigned bvh4_hit2(const Bvh4Node *n, const Bvh4Ray *w, __m128d wlo, __m128d whi,
                                 int h, double t0[4])
{
    __m128d nx = slab2(&n->bb[w->near[0]][h], w->o[0], w->inv[0]);
    __m128d fx = slab2(&n->bb[w->far[0]][h], w->o[0], w->inv[0]);
    __m128d ny = slab2(&n->bb[w->near[1]][h], w->o[1], w->inv[1]);
    __m128d fy = slab2(&n->bb[w->far[1]][h], w->o[1], w->inv[1]);
    __m128d nz = slab2(&n->bb[w->near[2]][h], w->o[2], w->inv[2]);
    __m128d fz = slab2(&n->bb[w->far[2]][h], w->o[2], w->inv[2]);
    __m128d lo = _mm_max_pd(_mm_max_pd(nx, ny), nz);
    __m128d hi = _mm_min_pd(_mm_min_pd(fx, fy), fz);
    _mm_storeu_pd(&t0[h], lo);
    /* lo <= hi, hi >= tmin and lo <= tmax, as max(lo, tmin) <= min(hi, tmax) */
    __m128d ok = _mm_cmple_pd(_mm_max_pd(lo, wlo), _mm_min_pd(hi, whi));
    return (unsigned)_mm_movemask_pd(ok);
}
#endif

/* bvh4_hit for a ray with a zero direction component: box_hit_axial per child. */
KERNEL_INLINE unsigned bvh4_hit_axial(const Bvh4Node *n, const Bvh4Ray *w, double tmin,
                                      double tmax, double t0[4])
{
    unsigned m = 0;
    /* box_hit_axial orders each slab's two faces, so an unused slot's empty box would
     * become the whole space: those are skipped (their t0 set all the same) */
    for (uint32_t k = 0; k < 4; k++) {
        t0[k] = CSG_INF;
        if (k >= n->n)
            continue;
        CsgBox b = {{n->bb[0][k], n->bb[1][k], n->bb[2][k]},
                    {n->bb[3][k], n->bb[4][k], n->bb[5][k]}};
        double c;
        m |= (unsigned)(box_hit_axial(&b, w->r, &t0[k], &c) && c >= tmin && t0[k] <= tmax)
             << k;
    }
    return m;
}

/* The boxes of wide node n that the ray crosses within [tmin, tmax] (tmin <= tmax), as bits
 * 0..3, with each crossed box's entry (not clamped to tmin) in t0[k].  The same arithmetic
 * as bvh_node_hit (differences, products, max and min in double), so a box is crossed here
 * exactly when bvh_node_hit says so; with SSE2 two children share each instruction.
 * Inlined into each traversal loop. */
KERNEL_INLINE unsigned bvh4_hit(const Bvh4Node *n, const Bvh4Ray *w, double tmin, double tmax,
                                double t0[4])
{
    unsigned m = 0;
    if (w->r->axial)
        return bvh4_hit_axial(n, w, tmin, tmax, t0);
#ifdef __SSE2__
    const __m128d wlo = _mm_set1_pd(tmin), whi = _mm_set1_pd(tmax);
    m = bvh4_hit2(n, w, wlo, whi, 0, t0) | bvh4_hit2(n, w, wlo, whi, 2, t0) << 2;
#else
    for (int k = 0; k < 4; k++) {
        double nx = (n->bb[w->near[0]][k] - w->o[0]) * w->inv[0];
        double fx = (n->bb[w->far[0]][k] - w->o[0]) * w->inv[0];
        double ny = (n->bb[w->near[1]][k] - w->o[1]) * w->inv[1];
        double fy = (n->bb[w->far[1]][k] - w->o[1]) * w->inv[1];
        double nz = (n->bb[w->near[2]][k] - w->o[2]) * w->inv[2];
        double fz = (n->bb[w->far[2]][k] - w->o[2]) * w->inv[2];
        double lo = nx > ny ? nx : ny, hi = fx < fy ? fx : fy;
        lo = nz > lo ? nz : lo;
        hi = fz < hi ? fz : hi;
        t0[k] = lo;
        m |= (unsigned)(lo <= hi && hi >= tmin && lo <= tmax) << k;
    }
#endif
    return m;
}

#if KERNEL_AVX
/* Does this CPU run AVX?  A load and a test (libgcc's cpu model, set before main). */
static inline bool kernel_avx(void) { return __builtin_cpu_supports("avx"); }

/* AVX_INLINE: compiled for AVX and so inlined only into functions compiled for AVX.  Not
 * always_inline (GCC and clang refuse that into the generic walk bodies below, which are
 * instantiated for AVX by their callers); static and small, so inlined all the same. */
#define AVX_INLINE static inline __attribute__((target("avx")))

/* (face - o) * inv for the four children's faces at f. */
AVX_INLINE __m256d slab4(const double *f, __m256d o, __m256d inv)
{
    return _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(f), o), inv);
}

/* A Bvh4Ray's origin and inverse direction in four lanes, for the AVX box tests. */
typedef struct Bvh4Ray4 { __m256d o[3], inv[3]; } Bvh4Ray4;

AVX_INLINE void bvh4_ray4(const KRay *r, Bvh4Ray4 *v)
{
    for (int i = 0; i < 3; i++) {
        v->o[i] = _mm256_set1_pd(r->r.o[i]);
        v->inv[i] = _mm256_set1_pd(r->inv[i]);
    }
}

/* bvh4_hit for a ray of octant oct (Bvh4Ray.oct) without a zero direction component, with
 * the four children in one AVX instruction each, and the entries stored only if t0 is not
 * NULL (shadow rays need none).  Per lane the same IEEE operations in the same order as the
 * SSE2 form (maxpd, minpd and cmplepd keep their meaning at 256 bits), so the same boxes
 * are crossed with the same entries.  Inlined where oct is a constant, the faces are fixed
 * offsets.  Axial rays stay with bvh4_hit. */
AVX_INLINE unsigned bvh4_hit_avx(const Bvh4Node *n, const Bvh4Ray4 *v, double tmin,
                                 double tmax, unsigned oct, double *t0)
{
    __m256d nx = slab4(n->bb[oct & 1 ? 3 : 0], v->o[0], v->inv[0]);
    __m256d fx = slab4(n->bb[oct & 1 ? 0 : 3], v->o[0], v->inv[0]);
    __m256d ny = slab4(n->bb[oct & 2 ? 4 : 1], v->o[1], v->inv[1]);
    __m256d fy = slab4(n->bb[oct & 2 ? 1 : 4], v->o[1], v->inv[1]);
    __m256d nz = slab4(n->bb[oct & 4 ? 5 : 2], v->o[2], v->inv[2]);
    __m256d fz = slab4(n->bb[oct & 4 ? 2 : 5], v->o[2], v->inv[2]);
    __m256d lo = _mm256_max_pd(_mm256_max_pd(nx, ny), nz);
    __m256d hi = _mm256_min_pd(_mm256_min_pd(fx, fy), fz);
    if (t0)
        _mm256_storeu_pd(t0, lo);
    __m256d ok = _mm256_cmp_pd(_mm256_max_pd(lo, _mm256_set1_pd(tmin)),
                               _mm256_min_pd(hi, _mm256_set1_pd(tmax)), _CMP_LE_OS);
    return (unsigned)_mm256_movemask_pd(ok);
}

/* Four rays' numbers in lanes (lane i: ray i), for the four-ray tests. */
typedef struct KRay4 { __m256d o[3], d[3], inv[3], dd, dlen, idd, idlen; } KRay4;

/* box_hit on b for the four rays of R, which share kr0's octant and have no zero direction
 * component, each lane box_hit's operations in its order (so each ray's own answer): the
 * rays whose lines cross b within their windows, lane i's crossing [t0, t1] taken where
 * t1 >= wlo and t0 <= whi in lane i, as bits. */
AVX_INLINE unsigned box4(const CsgBox *b, const KRay *kr0, const KRay4 *R, __m256d wlo,
                         __m256d whi)
{
    __m256d n[3], f[3];
    for (int a = 0; a < 3; a++) {
        double near = kr0->neg[a] ? b->hi[a] : b->lo[a], far = kr0->neg[a] ? b->lo[a] : b->hi[a];
        n[a] = (_mm256_set1_pd(near) - R->o[a]) * R->inv[a];
        f[a] = (_mm256_set1_pd(far) - R->o[a]) * R->inv[a];
    }
    __m256d lo = _mm256_max_pd(n[2], _mm256_max_pd(n[0], n[1]));
    __m256d hi = _mm256_min_pd(f[2], _mm256_min_pd(f[0], f[1]));
    __m256d ok = _mm256_and_pd(_mm256_cmp_pd(lo, hi, _CMP_LE_OQ),
                               _mm256_and_pd(_mm256_cmp_pd(hi, wlo, _CMP_GE_OQ),
                                             _mm256_cmp_pd(lo, whi, _CMP_LE_OQ)));
    return (unsigned)_mm256_movemask_pd(ok);
}

/* Child k of wide node b against the four rays of R, all of octant oct: the rays that cross
 * its box within [tmin, tmax] (lane bits), each ray's entry in *lo.  Lane i is ray i with
 * bvh4_hit_avx's operations for that box in its order (the same faces for the octant), so
 * each ray crosses exactly the boxes its own walk crosses. */
AVX_INLINE unsigned child4(const Bvh4Node *b, int k, const KRay4 *R, unsigned oct,
                           __m256d tmin, __m256d tmax, __m256d *lo)
{
    const int nf[3] = {oct & 1 ? 3 : 0, oct & 2 ? 4 : 1, oct & 4 ? 5 : 2};
    const int ff[3] = {oct & 1 ? 0 : 3, oct & 2 ? 1 : 4, oct & 4 ? 2 : 5};
    __m256d l = _mm256_max_pd(
        _mm256_max_pd((_mm256_set1_pd(b->bb[nf[0]][k]) - R->o[0]) * R->inv[0],
                      (_mm256_set1_pd(b->bb[nf[1]][k]) - R->o[1]) * R->inv[1]),
        (_mm256_set1_pd(b->bb[nf[2]][k]) - R->o[2]) * R->inv[2]);
    __m256d h = _mm256_min_pd(
        _mm256_min_pd((_mm256_set1_pd(b->bb[ff[0]][k]) - R->o[0]) * R->inv[0],
                      (_mm256_set1_pd(b->bb[ff[1]][k]) - R->o[1]) * R->inv[1]),
        (_mm256_set1_pd(b->bb[ff[2]][k]) - R->o[2]) * R->inv[2]);
    *lo = l;
    return (unsigned)_mm256_movemask_pd(
        _mm256_cmp_pd(_mm256_max_pd(l, tmin), _mm256_min_pd(h, tmax), _CMP_LE_OS));
}

/* sphere_roots for the four rays of R, lane i ray i with the same operations in the same
 * order: the lanes that cross the sphere (bits), their entries and exits into t0 and t1. */
AVX_INLINE unsigned sphere_roots4(const double c[3], double r2, const KRay4 *R, double t0[4],
                                  double t1[4])
{
    __m256d oc[3];
    for (int a = 0; a < 3; a++)
        oc[a] = R->o[a] - _mm256_set1_pd(c[a]);
    __m256d tc = -(oc[0] * R->d[0] + oc[1] * R->d[1] + oc[2] * R->d[2]) * R->idd;
    __m256d f0 = oc[0] + tc * R->d[0], f1 = oc[1] + tc * R->d[1], f2 = oc[2] + tc * R->d[2];
    __m256d h2 = _mm256_set1_pd(r2) - (f0 * f0 + f1 * f1 + f2 * f2);
    __m256d h = _mm256_sqrt_pd(h2) * R->idlen;
    _mm256_storeu_pd(t0, tc - h);
    _mm256_storeu_pd(t1, tc + h);
    return (unsigned)_mm256_movemask_pd(_mm256_cmp_pd(h2, _mm256_setzero_pd(), _CMP_GT_OQ));
}

/* prim.c: prim_query for four rays of one octant without a zero direction component, the
 * rays `lanes` (bits) of kr, their numbers in R: n[i] intervals of ray i into out[i] (room
 * for 2), the same ends and counters as prim_query for each.  False (nothing done) for a
 * primitive it has no four-lane form of. */
bool prim_query4(const CsgPrim *p, const KRay kr[4], const KRay4 *R, unsigned lanes,
                 CsgStats *st, CsgInterval *const out[4], int n[4]);
#endif

/* The boxes of wide node b that a shadow ray crosses within [tmin, tmax] (wlo, whi), as
 * bits 0..3: bvh4_hit without the entries, for rays of octant oct (Bvh4Ray.oct), a constant
 * where this is inlined, so the faces are fixed offsets and the walk keeps its registers.
 * The same arithmetic as bvh4_hit, so the same boxes are crossed. */
#ifdef __SSE2__
KERNEL_INLINE unsigned shadow_hit4(const Bvh4Node *b, const Bvh4Ray *w, __m128d wlo,
                                   __m128d whi, unsigned oct)
{
    unsigned m = 0;
    for (int h = 0; h < 4; h += 2) {
        __m128d nx = slab2(&b->bb[oct & 1 ? 3 : 0][h], w->o[0], w->inv[0]);
        __m128d fx = slab2(&b->bb[oct & 1 ? 0 : 3][h], w->o[0], w->inv[0]);
        __m128d ny = slab2(&b->bb[oct & 2 ? 4 : 1][h], w->o[1], w->inv[1]);
        __m128d fy = slab2(&b->bb[oct & 2 ? 1 : 4][h], w->o[1], w->inv[1]);
        __m128d nz = slab2(&b->bb[oct & 4 ? 5 : 2][h], w->o[2], w->inv[2]);
        __m128d fz = slab2(&b->bb[oct & 4 ? 2 : 5][h], w->o[2], w->inv[2]);
        __m128d lo = _mm_max_pd(_mm_max_pd(nx, ny), nz);
        __m128d hi = _mm_min_pd(_mm_min_pd(fx, fy), fz);
        __m128d ok = _mm_cmple_pd(_mm_max_pd(lo, wlo), _mm_min_pd(hi, whi));
        m |= (unsigned)_mm_movemask_pd(ok) << h;
    }
    return m;
}
#endif


#endif
