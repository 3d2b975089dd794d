/* mesh.c - polyhedra, imported meshes and polygons compiled into world space (mesh.h): the
 * topology check (closed, consistently wound), faces triangulated by ear clipping, corners
 * moved to world space, smooth corner normals (given, or averaged within a crease angle),
 * the triangles' SAH BVH (bvh.c), and the surfaces' place in the world.  meshray.c answers
 * the ray queries. */
#include "mesh.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---- topology ---------------------------------------------------------------------------- */

/* ORDER CsgTopology */
static const char *const topo_text[] = {
    "was not checked", "is closed", "belongs to one face only", "belongs to more than two faces",
    "is traversed the same way by two faces", "has no face with three distinct points",
};

const char *csg_topology_text(int topology)
{
    return topology >= 0 && topology <= CSG_TOPO_EMPTY ? topo_text[topology] : "?";
}

/* Directed edges bucketed by their lower point (compressed rows): the entry of a -> b in
 * bucket min(a, b) is max(a, b) << 1 | (a > b).  A point has a handful of edges, so a
 * lookup scans a few entries, and the whole index is two arrays, not a sparse table. */
typedef struct EdgeSet {
    uint32_t *start;    /* npoints + 1 offsets into ent */
    uint32_t *ent;
    uint32_t *fill;     /* while filling: the next free entry of each bucket */
} EdgeSet;

/* How many faces traverse a -> b. */
static uint32_t edge_count(const EdgeSet *e, uint32_t a, uint32_t b)
{
    uint32_t lo = a < b ? a : b, want = (a < b ? b : a) << 1 | (a > b), n = 0;
    for (uint32_t i = e->start[lo]; i < e->start[lo + 1]; i++)
        n += e->ent[i] == want;
    return n;
}

/* The k-th point of face f with consecutive repeats (and a closing repeat) skipped: the
 * face's distinct corners go to out (at most cap), their number is returned. */
static uint32_t face_corners(const CsgNode *n, size_t f, uint32_t *out, uint32_t cap)
{
    uint32_t a = n->u.poly.face_start[f], e = n->u.poly.face_start[f + 1], k = 0;
    for (uint32_t i = a; i < e && k < cap; i++) {
        uint32_t v = n->u.poly.indices[i];
        if (k == 0 || out[k - 1] != v)
            out[k++] = v;
    }
    while (k > 1 && out[k - 1] == out[0])
        k--;
    return k;
}

/* Calls fn on each directed edge of each face with three or more distinct corners, in face
 * order; stops at a non-zero return. */
typedef int (*EdgeFn)(void *ctx, uint32_t a, uint32_t b);
static int each_edge(const CsgNode *n, uint32_t *buf, uint32_t cap, EdgeFn fn, void *ctx)
{
    for (size_t f = 0; f < n->u.poly.nfaces; f++) {
        uint32_t k = face_corners(n, f, buf, cap);
        if (k < 3)
            continue;
        for (uint32_t i = 0; i < k; i++) {
            int rc = fn(ctx, buf[i], buf[(i + 1) % k]);
            if (rc)
                return rc;
        }
    }
    return 0;
}

static int count_edge(void *ctx, uint32_t a, uint32_t b)
{
    ((EdgeSet *)ctx)->start[(a < b ? a : b) + 1]++;
    return 0;
}

static int add_edge(void *ctx, uint32_t a, uint32_t b)
{
    EdgeSet *e = ctx;
    e->ent[e->fill[a < b ? a : b]++] = (a < b ? b : a) << 1 | (a > b);
    return 0;
}

typedef struct Verdict { const EdgeSet *set; int topo; uint32_t a, b; } Verdict;

static int judge_edge(void *ctx, uint32_t a, uint32_t b)
{
    Verdict *v = ctx;
    uint32_t ab = edge_count(v->set, a, b), ba = edge_count(v->set, b, a);
    if (ab == 1 && ba == 1)
        return 0;
    v->topo = ab + ba > 2 ? CSG_TOPO_NONMANIFOLD : ba == 0 && ab == 1 ? CSG_TOPO_OPEN
                                                                       : CSG_TOPO_MISWOUND;
    v->a = a;
    v->b = b;
    return 1;
}

static uint32_t max_face(const CsgNode *n)
{
    uint32_t mx = 3;
    for (size_t f = 0; f < n->u.poly.nfaces; f++) {
        uint32_t k = n->u.poly.face_start[f + 1] - n->u.poly.face_start[f];
        if (k > mx)
            mx = k;
    }
    return mx;
}

int csg_mesh_check(const CsgNode *n, CsgMem *mem, uint32_t edge[2])
{
    size_t np = n->u.poly.npoints;
    size_t nidx = n->u.poly.nfaces ? n->u.poly.face_start[n->u.poly.nfaces] : 0;
    uint32_t cap = max_face(n);
    size_t sb = (np + 2) * sizeof(uint32_t), eb = (nidx + 1) * sizeof(uint32_t);
    EdgeSet e = {csg_mem_realloc(mem, NULL, 0, sb), csg_mem_realloc(mem, NULL, 0, eb),
                 csg_mem_realloc(mem, NULL, 0, sb)};
    uint32_t *buf = csg_mem_realloc(mem, NULL, 0, cap * sizeof *buf);
    int rc = -1;
    edge[0] = edge[1] = 0;
    if (e.start && e.ent && e.fill && buf) {
        memset(e.start, 0, sb);
        each_edge(n, buf, cap, count_edge, &e);
        for (size_t i = 0; i < np; i++)
            e.start[i + 1] += e.start[i];
        memcpy(e.fill, e.start, sb);
        each_edge(n, buf, cap, add_edge, &e);
        Verdict v = {&e, CSG_TOPO_CLOSED, 0, 0};
        each_edge(n, buf, cap, judge_edge, &v);
        rc = e.start[np] == 0 ? CSG_TOPO_EMPTY : v.topo;
        edge[0] = v.a;
        edge[1] = v.b;
    }
    csg_mem_free(mem, e.start, sb);
    csg_mem_free(mem, e.ent, eb);
    csg_mem_free(mem, e.fill, sb);
    csg_mem_free(mem, buf, cap * sizeof *buf);
    return rc;
}

/* ---- triangulation ----------------------------------------------------------------------- */

/* The triangles being built: corner point indices, counter-clockwise seen from outside. */
typedef struct Tris {
    CsgMem *mem;
    uint32_t (*v)[3];
    size_t count, cap;
    bool oom;
} Tris;

static void tris_add(Tris *t, uint32_t a, uint32_t b, uint32_t c)
{
    if (t->count == t->cap) {
        size_t ncap = t->cap ? t->cap * 2 : 64;
        void *p = csg_mem_realloc(t->mem, t->v, t->cap * sizeof *t->v, ncap * sizeof *t->v);
        if (!p) {
            t->oom = true;
            return;
        }
        t->v = p;
        t->cap = ncap;
    }
    t->v[t->count][0] = a;
    t->v[t->count][1] = b;
    t->v[t->count][2] = c;
    t->count++;
}

/* Newell's normal of a loop of points (any winding, robust to collinear corners). */
static void newell(const double *pts, const uint32_t *idx, uint32_t k, double n[3])
{
    n[0] = n[1] = n[2] = 0;
    for (uint32_t i = 0; i < k; i++) {
        const double *p = pts + 3 * (size_t)idx[i], *q = pts + 3 * (size_t)idx[(i + 1) % k];
        n[0] += (p[1] - q[1]) * (p[2] + q[2]);
        n[1] += (p[2] - q[2]) * (p[0] + q[0]);
        n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
}

static int major_axis(const double n[3])
{
    return fabs(n[0]) >= fabs(n[1]) ? (fabs(n[0]) >= fabs(n[2]) ? 0 : 2)
                                    : (fabs(n[1]) >= fabs(n[2]) ? 1 : 2);
}

typedef struct Proj { const double *pts; int a, b; double s; } Proj;

/* Twice the signed area of (p, q, r) on the projection, times the loop's orientation. */
static double turn(const Proj *pr, uint32_t p, uint32_t q, uint32_t r)
{
    const double *P = pr->pts + 3 * (size_t)p, *Q = pr->pts + 3 * (size_t)q,
                 *R = pr->pts + 3 * (size_t)r;
    return pr->s * ((Q[pr->a] - P[pr->a]) * (R[pr->b] - P[pr->b]) -
                    (R[pr->a] - P[pr->a]) * (Q[pr->b] - P[pr->b]));
}

static bool same_point(const double *pts, uint32_t i, uint32_t j)
{
    const double *p = pts + 3 * (size_t)i, *q = pts + 3 * (size_t)j;
    return p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
}

/* Is corner c of the working loop w[0..k) an ear: strictly convex, no other corner in or on
 * the triangle it cuts off? */
static bool is_ear(const Proj *pr, const uint32_t *w, uint32_t k, uint32_t c)
{
    uint32_t p = w[(c + k - 1) % k], q = w[c], r = w[(c + 1) % k];
    if (!(turn(pr, p, q, r) > 0))
        return false;
    for (uint32_t i = 0; i < k; i++) {
        uint32_t x = w[i];
        if (same_point(pr->pts, x, p) || same_point(pr->pts, x, q) || same_point(pr->pts, x, r))
            continue;
        if (turn(pr, p, q, x) >= 0 && turn(pr, q, r, x) >= 0 && turn(pr, r, p, x) >= 0)
            return false;
    }
    return true;
}

/* Ear clipping of a face whose corners w[0..k) are clockwise seen from outside (OpenSCAD's
 * polyhedron winding), on the projection that keeps the most of its area.  Collinear
 * corners are never ear tips, so they stay corners of the triangles and a neighbour's edge
 * through them is matched exactly.  A face with no ear left (self-crossing) is finished as
 * a fan.  w is consumed. */
static void triangulate(Tris *t, const double *pts, uint32_t *w, uint32_t k)
{
    if (k == 3) {
        tris_add(t, w[0], w[2], w[1]);
        return;
    }
    double n[3];
    newell(pts, w, k, n);
    int ax = major_axis(n);
    Proj pr = {pts, (ax + 1) % 3, (ax + 2) % 3, n[ax] >= 0 ? 1.0 : -1.0};
    while (k > 3 && !t->oom) {
        uint32_t c = 0;
        while (c < k && !is_ear(&pr, w, k, c))
            c++;
        if (c == k) {
            c = 0;
            while (c < k && !(turn(&pr, w[(c + k - 1) % k], w[c], w[(c + 1) % k]) > 0))
                c++;
            if (c == k)
                break;  /* all collinear: no area to cover */
        }
        tris_add(t, w[(c + k - 1) % k], w[(c + 1) % k], w[c]);  /* reversed: outward CCW */
        memmove(w + c, w + c + 1, (k - c - 1) * sizeof *w);
        k--;
    }
    if (k == 3)
        tris_add(t, w[0], w[2], w[1]);
}

/* ---- building ---------------------------------------------------------------------------- */

static void xform_point(const CsgMat4 *m, const double p[3], double out[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = m->m[i][0] * p[0] + m->m[i][1] * p[1] + m->m[i][2] * p[2] + m->m[i][3];
}

static double det3(const CsgMat4 *m)
{
    const double (*a)[4] = m->m;
    return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
           a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
           a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
}

/* The cofactor matrix of M's 3x3 part: det(M) M^-T, which maps normals (up to scale). */
static void cofactor(const CsgMat4 *m, double c[3][3])
{
    const double (*a)[4] = m->m;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            c[i][j] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];
        }
}

static void unit(double v[3])
{
    double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (l > 0)
        for (int i = 0; i < 3; i++)
            v[i] /= l;
}

static void tri_cross(const double *wp, const uint32_t v[3], double n[3])
{
    const double *a = wp + 3 * (size_t)v[0], *b = wp + 3 * (size_t)v[1],
                 *c = wp + 3 * (size_t)v[2];
    double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    n[0] = e1[1] * e2[2] - e1[2] * e2[1];
    n[1] = e1[2] * e2[0] - e1[0] * e2[2];
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

typedef struct Job {
    CsgWorld *w;
    CsgMem *mem;
    const CsgNode *n;
    const CsgMat4 *m;
    double *wp;            /* world points, 3 per point (heap) */
    Tris t;
    Mesh *mesh;
} Job;

/* Corner normals within the crease angle, in the mesh's own space (as given normals are, and
 * as POV-Ray's smooth triangles hold them): each corner takes the area-weighted sum of the
 * normals of the triangles around its point whose normal is within the angle of its own
 * triangle's (the raw cross product is twice the area times the unit normal). */
static int crease_normals(Job *j, double (*cn)[3][3])
{
    size_t np = j->n->u.poly.npoints, nt = j->t.count;
    size_t *start = csg_mem_realloc(j->mem, NULL, 0, (np + 1) * sizeof *start);
    uint32_t *adj = csg_mem_realloc(j->mem, NULL, 0, (3 * nt + 1) * sizeof *adj);
    double (*fn)[3] = csg_mem_realloc(j->mem, NULL, 0, (nt + 1) * sizeof *fn);
    int rc = -1;
    if (start && adj && fn) {
        memset(start, 0, (np + 1) * sizeof *start);
        for (size_t t = 0; t < nt; t++)
            for (int k = 0; k < 3; k++)
                start[j->t.v[t][k] + 1]++;
        for (size_t i = 0; i < np; i++)
            start[i + 1] += start[i];
        double sg = det3(j->m) < 0 ? -1.0 : 1.0;  /* a mirror turned the winding over */
        for (size_t t = 0; t < nt; t++) {
            tri_cross(j->n->u.poly.points, j->t.v[t], fn[t]);
            for (int i = 0; i < 3; i++)
                fn[t][i] *= sg;
            for (int k = 0; k < 3; k++)
                adj[start[j->t.v[t][k]]++] = (uint32_t)t;
        }
        for (size_t i = np; i > 0; i--)  /* undo the fill's advance */
            start[i] = start[i - 1];
        start[0] = 0;
        double cmin = cos(j->n->u.poly.crease * M_PI / 180.0);
        for (size_t t = 0; t < nt; t++) {
            double me[3] = {fn[t][0], fn[t][1], fn[t][2]};
            unit(me);
            for (int k = 0; k < 3; k++) {
                uint32_t v = j->t.v[t][k];
                double *out = cn[t][k];
                out[0] = out[1] = out[2] = 0;
                for (size_t a = start[v]; a < start[v + 1]; a++) {
                    const double *o = fn[adj[a]];
                    double ol = sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]);
                    if (adj[a] != t && !(me[0] * o[0] + me[1] * o[1] + me[2] * o[2] >=
                                         cmin * ol))
                        continue;
                    for (int i = 0; i < 3; i++)
                        out[i] += o[i];
                }
                unit(out);
            }
        }
        rc = 0;
    }
    csg_mem_free(j->mem, start, (np + 1) * sizeof *start);
    csg_mem_free(j->mem, adj, (3 * nt + 1) * sizeof *adj);
    csg_mem_free(j->mem, fn, (nt + 1) * sizeof *fn);
    return rc;
}

/* Given normals, one per point, carried to world space by the inverse transpose. */
/* Given normals, one per point, made unit in the mesh's own space. */
static void given_normals(Job *j, double (*cn)[3][3])
{
    for (size_t t = 0; t < j->t.count; t++)
        for (int k = 0; k < 3; k++) {
            const double *g = j->n->u.poly.normals + 3 * (size_t)j->t.v[t][k];
            for (int i = 0; i < 3; i++)
                cn[t][k][i] = g[i];
            unit(cn[t][k]);
        }
}

/* The smooth normals' map to the world: M^-T.  A corner normal is kept in the mesh's own
 * space and the interpolated sum carried by it, so the interpolation commutes with the
 * transform as in POV-Ray, which interpolates in object space (non-uniform scales too). */
static void normal_map(Job *j)
{
    double c[3][3];
    cofactor(j->m, c);
    double det = det3(j->m);  /* cofactors are det * M^-T */
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            j->mesh->nt[i][k] = c[i][k] * (1.0 / det);
    j->mesh->cn_local = true;
}

typedef struct BoxCtx { const MeshTri *tris; double pad; } BoxCtx;

/* A triangle's box, grown by pad: a ray through a corner or along an edge meets the box
 * even when the slab test's rounding puts it an ulp outside (a miss there is a leak). */
static void tri_box(const void *ctx, uint32_t i, CsgBox *out)
{
    const BoxCtx *c = ctx;
    const MeshTri *tr = &c->tris[i];
    *out = box_empty();
    for (int k = 0; k < 3; k++)
        for (int a = 0; a < 3; a++) {
            if (tr->p[k][a] < out->lo[a]) out->lo[a] = tr->p[k][a];
            if (tr->p[k][a] > out->hi[a]) out->hi[a] = tr->p[k][a];
        }
    for (int a = 0; a < 3; a++) {
        out->lo[a] -= c->pad;
        out->hi[a] += c->pad;
    }
}

/* SAH cost of one triangle test, relative to a box test: an estimate from the arithmetic (a
 * watertight test does about twice a slab test's work), not a measurement. */
#define COST_TRI 2.0
enum { TRI_LEAF_MAX = 4 };

/* Puts tris (and cn) in the BVH's leaf order, in place: new[i] = old[items[i]], cycle by
 * cycle, with a bit per triangle for the ones already placed. */
static int permute(CsgMem *mem, const uint32_t *items, size_t nt, MeshTri *tris,
                   double (*cn)[3][3])
{
    size_t nb = (nt + 63) / 64 * sizeof(uint64_t);
    uint64_t *done = csg_mem_realloc(mem, NULL, 0, nb);
    if (!done)
        return -1;
    memset(done, 0, nb);
    for (size_t i = 0; i < nt; i++) {
        if (done[i / 64] >> (i % 64) & 1)
            continue;
        MeshTri t0 = tris[i];
        double c0[3][3];
        if (cn)
            memcpy(c0, cn[i], sizeof c0);
        size_t k = i;
        for (;;) {
            done[k / 64] |= 1ull << (k % 64);
            size_t from = items[k];
            if (from == i)
                break;
            tris[k] = tris[from];
            if (cn)
                memcpy(cn[k], cn[from], sizeof c0);
            k = from;
        }
        tris[k] = t0;
        if (cn)
            memcpy(cn[k], c0, sizeof c0);
    }
    csg_mem_free(mem, done, nb);
    return 0;
}

/* The triangles in world space, their BVH, and the triangles (and normals) put in the
 * BVH's leaf order. */
static int finish_triangles(Job *j, double (*cn)[3][3])
{
    Mesh *me = j->mesh;
    CsgArena *ar = &j->w->arena;
    size_t nt = j->t.count;
    MeshTri *tris = csg_arena_alloc(ar, nt * sizeof *tris);
    double (*cn2)[3][3] = cn ? csg_arena_alloc(ar, nt * sizeof *cn2) : NULL;
    if (!tris || (cn && !cn2))
        return -1;
    double big = 0;
    size_t kept = 0;
    me->box = box_empty();  /* exact: the BVH's boxes are padded, the solid's bounds not */
    for (size_t t = 0; t < nt; t++) {
        bool finite = true;
        for (int k = 0; k < 3; k++)
            for (int a = 0; a < 3; a++)
                finite &= isfinite(j->wp[3 * (size_t)j->t.v[t][k] + (size_t)a]) != 0;
        if (!finite) {
            /* a corner at nan or infinity (a bad point, a huge scale): left out, and the mesh
               around the hole is open, a surface, as the export writes it */
            me->surface = me->holed = true;
            continue;
        }
        for (int k = 0; k < 3; k++) {
            const double *q = j->wp + 3 * (size_t)j->t.v[t][k];
            memcpy(tris[kept].p[k], q, sizeof tris[kept].p[k]);
            for (int a = 0; a < 3; a++) {
                big = fabs(q[a]) > big ? fabs(q[a]) : big;
                me->box.lo[a] = q[a] < me->box.lo[a] ? q[a] : me->box.lo[a];
                me->box.hi[a] = q[a] > me->box.hi[a] ? q[a] : me->box.hi[a];
            }
        }
        if (cn)
            memcpy(cn2[kept], cn[t], sizeof cn2[kept]);
        kept++;
    }
    nt = kept;
    if (nt == 0)
        return 0;
    BoxCtx bc = {tris, CSG_EPS_BOX_PAD * (big > 1 ? big : 1.0)};
    Bvh *bvh = bvh_build_fn(ar, (uint32_t)nt, tri_box, &bc, COST_TRI, TRI_LEAF_MAX);
    if (!bvh || permute(j->mem, bvh->items, nt, tris, cn2))  /* corners are finite, so */
        return -1;                                           /* nothing is loose */
    me->tris = tris;
    me->bvh = bvh;
    me->cn = cn2;
    me->ntris = (uint32_t)nt;
    return 0;
}

/* Triangulates every face into j->t, world points in j->wp. */
static int make_triangles(Job *j)
{
    const CsgNode *n = j->n;
    uint32_t cap = max_face(n);
    uint32_t *w = csg_mem_realloc(j->mem, NULL, 0, cap * sizeof *w);
    size_t nidx = n->u.poly.nfaces ? n->u.poly.face_start[n->u.poly.nfaces] : 0;
    size_t want = nidx > 2 * n->u.poly.nfaces ? nidx - 2 * n->u.poly.nfaces : 0;
    if (want) {  /* a face of k corners makes k - 2 triangles: room for all at once */
        j->t.v = csg_mem_realloc(j->mem, NULL, 0, want * sizeof *j->t.v);
        j->t.cap = j->t.v ? want : 0;
    }
    if (!w || (want && !j->t.v)) {
        csg_mem_free(j->mem, w, w ? cap * sizeof *w : 0);
        return -1;
    }
    for (size_t f = 0; f < n->u.poly.nfaces && !j->t.oom; f++) {
        uint32_t k = face_corners(n, f, w, cap);
        if (k >= 3)
            triangulate(&j->t, n->u.poly.points, w, k);
    }
    csg_mem_free(j->mem, w, cap * sizeof *w);
    if (j->t.oom)
        return -1;
    if (det3(j->m) < 0)  /* a mirror turns the winding over */
        for (size_t t = 0; t < j->t.count; t++) {
            uint32_t x = j->t.v[t][1];
            j->t.v[t][1] = j->t.v[t][2];
            j->t.v[t][2] = x;
        }
    double vol = 0;
    for (size_t t = 0; t < j->t.count; t++) {
        const double *a = j->wp + 3 * (size_t)j->t.v[t][0];
        double c[3];
        tri_cross(j->wp, j->t.v[t], c);
        vol += (a[0] * c[0] + a[1] * c[1] + a[2] * c[2]) / 6.0;
    }
    if (!j->mesh->surface && vol < 0) {  /* wound inside out throughout: the same solid */
        vol = -vol;
        for (size_t t = 0; t < j->t.count; t++) {
            uint32_t x = j->t.v[t][1];
            j->t.v[t][1] = j->t.v[t][2];
            j->t.v[t][2] = x;
        }
    }
    j->mesh->volume = j->mesh->surface ? (double)NAN : vol;
    return 0;
}

static int build_triangles(Job *j)
{
    if (make_triangles(j))
        return -1;
    if (j->t.count == 0)
        return 0;
    double (*cn)[3][3] = NULL;
    size_t cnb = j->t.count * sizeof *cn;
    bool smooth = j->n->u.poly.normals || j->n->u.poly.crease > 0;
    if (smooth && !(cn = csg_mem_realloc(j->mem, NULL, 0, cnb)))
        return -1;
    int rc = 0;
    if (j->n->u.poly.normals)
        given_normals(j, cn);
    else if (smooth)
        rc = crease_normals(j, cn);
    if (smooth)
        normal_map(j);
    if (!rc)
        rc = finish_triangles(j, cn);
    csg_mem_free(j->mem, cn, cn ? cnb : 0);
    return rc;
}

static void cross3(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}
static double sumsq3(const double a[3])
{
    return a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
}
/* a scaled by the reciprocal of its length, as POV-Ray normalises */
static void pov_unit(double a[3])
{
    double k = 1.0 / sqrt(sumsq3(a));
    for (int i = 0; i < 3; i++)
        a[i] *= k;
}

size_t csg_polygon_pov_loops(const CsgNode *n, uint32_t *out)
{
    const double *pts = n->u.poly.points;
    size_t k = 0;
    for (size_t f = 0; f < n->u.poly.nfaces; f++) {
        const uint32_t *ix = n->u.poly.indices + n->u.poly.face_start[f];
        uint32_t len = n->u.poly.face_start[f + 1] - n->u.poly.face_start[f];
        for (uint32_t a = 0; a < len;) {
            uint32_t b = a + 1;  /* the part [a, b): up to the next return to its first point */
            while (b < len && !same_point(pts, ix[b], ix[a]))
                b++;
            if (b - a >= 3) {
                for (uint32_t i = a; i < b; i++)
                    out[k++] = ix[i];
                out[k++] = ix[a];
            }
            a = b;
        }
    }
    return k;
}

/* POV-Ray's frame of a polygon's plane from its points pt (o the first point; u the first
 * point away from it, v the next one off that line; then w = u x v, u = v x w, v = w x u,
 * each made unit) and the points in 2D on u and v (uv may be NULL).  False where POV-Ray
 * calls the polygon degenerate and draws nothing: its points collinear, or one off the plane
 * by more than 1e-10. */
static bool pov_frame(double (*pt)[3], uint32_t total, double u[3], double v[3],
                      double w[3], double (*uv)[2])
{
    const double *o = pt[0];
    uint32_t i = 1;
    for (; i < total; i++) {
        for (int c = 0; c < 3; c++)
            u[c] = pt[i][c] - o[c];
        if (sumsq3(u) > CSG_POV_POLY_EPS)
            break;
    }
    bool ok = i < total;
    for (i++; ok && i < total; i++) {
        for (int c = 0; c < 3; c++)
            v[c] = pt[i][c] - o[c];
        cross3(u, v, w);
        if (sumsq3(v) > CSG_POV_POLY_EPS && sumsq3(w) > CSG_POV_POLY_EPS)
            break;
    }
    if (!ok || i >= total)
        return false;
    cross3(v, w, u);
    cross3(w, u, v);
    pov_unit(u);
    pov_unit(v);
    pov_unit(w);
    for (i = 0; i < total; i++) {
        double x = pt[i][0] - o[0], y = pt[i][1] - o[1], z = pt[i][2] - o[2];
        if (fabs(x * w[0] + y * w[1] + z * w[2]) > CSG_POV_POLY_EPS)
            return false;
        if (uv) {
            uv[i][0] = x * u[0] + y * u[1] + z * u[2];
            uv[i][1] = x * v[0] + y * v[1] + z * v[2];
        }
    }
    return true;
}

bool csg_polygon_pov_degenerate(const CsgNode *n, CsgMem *mem, bool *out)
{
    size_t nidx = n->u.poly.nfaces ? n->u.poly.face_start[n->u.poly.nfaces] : 0;
    uint32_t *ix = csg_mem_realloc(mem, NULL, 0, (2 * nidx + 1) * sizeof *ix);
    if (!ix)
        return false;
    uint32_t total = (uint32_t)csg_polygon_pov_loops(n, ix);
    double (*pt)[3] = total ? csg_mem_realloc(mem, NULL, 0, total * sizeof *pt) : NULL;
    if (total && !pt) {
        csg_mem_free(mem, ix, (2 * nidx + 1) * sizeof *ix);
        return false;
    }
    for (uint32_t k = 0; k < total; k++)
        memcpy(pt[k], n->u.poly.points + 3 * (size_t)ix[k], sizeof *pt);
    double u[3], v[3], w[3], nn[3] = {0, 0, 0};
    for (size_t f = 0; f < n->u.poly.nfaces; f++) {  /* qcsg's plane, as build_polygon's */
        uint32_t a = n->u.poly.face_start[f], e = n->u.poly.face_start[f + 1];
        double ln[3];
        newell(n->u.poly.points, n->u.poly.indices + a, e - a, ln);
        for (int c = 0; c < 3; c++)
            nn[c] += ln[c];
    }
    bool drawn = nn[0] != 0 || nn[1] != 0 || nn[2] != 0;
    *out = drawn && total >= 3 && !pov_frame(pt, total, u, v, w, NULL);
    csg_mem_free(mem, pt, total * sizeof *pt);
    csg_mem_free(mem, ix, (2 * nidx + 1) * sizeof *ix);
    return true;
}

/* An even-odd polygon3d as POV-Ray's polygon sees it, so that rays through its edges agree:
 * the exported points (csg_polygon_pov_loops), POV-Ray's
 * frame from them (o the first point; u the first point away from it, v the next point off
 * that line; then w = u x v, u = v x w, v = w x u, each made unit), the points in 2D on u and
 * v, and the map into that frame.  Points are the node's own where the world matrix only
 * translates (the export writes them with a translate, which POV-Ray composes), else the
 * world points where the matrix keeps the axes.  Leaves me->pov false, and the plain test
 * on, under other matrices and where POV-Ray would call the polygon degenerate (collinear,
 * or a point off the plane by more than 1e-10). */
static int pov_polygon_frame(Job *j)
{
    const CsgNode *n = j->n;
    Mesh *me = j->mesh;
    const double (*a)[4] = j->m->m;
    bool moved = false;  /* the matrix is a translation: local points, then the translation */
    bool local = true;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            local &= a[r][c] == (r == c ? 1.0 : 0.0);
    moved = local && (a[0][3] != 0 || a[1][3] != 0 || a[2][3] != 0);
    /* from the world points only where the matrix keeps the axes (scales, quarter turns,
       mirrors): under other rotations POV-Ray's composed frame rounds too differently, and
       the plain test below agrees with it more often */
    int nonzero = 0;
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            nonzero += a[r][c] != 0;
    if (!local && nonzero != 3)
        return 0;
    const double *src = local ? n->u.poly.points : j->wp;
    size_t nidx = n->u.poly.nfaces ? n->u.poly.face_start[n->u.poly.nfaces] : 0;
    size_t cap = 2 * nidx + 1;
    uint32_t *ix = csg_mem_realloc(j->mem, NULL, 0, cap * sizeof *ix);
    if (!ix)
        return -1;
    uint32_t total = (uint32_t)csg_polygon_pov_loops(n, ix);
    double (*pt)[3] = total >= 3 ? csg_mem_realloc(j->mem, NULL, 0, total * sizeof *pt) : NULL;
    me->pov_uv = total >= 3 ? csg_arena_alloc(&j->w->arena, total * sizeof *me->pov_uv) : NULL;
    if (total < 3 || !pt || !me->pov_uv) {
        csg_mem_free(j->mem, pt, pt ? total * sizeof *pt : 0);
        csg_mem_free(j->mem, ix, cap * sizeof *ix);
        return total < 3 ? 0 : -1;
    }
    for (uint32_t k = 0; k < total; k++)
        memcpy(pt[k], src + 3 * (size_t)ix[k], sizeof *pt);
    csg_mem_free(j->mem, ix, cap * sizeof *ix);
    const double *o = pt[0];
    double u[3], v[3], w[3];
    bool ok = pov_frame(pt, total, u, v, w, me->pov_uv);
    if (ok) {
        /* rows 0..2: the frame's axes as columns; row 3: the first point moved to the origin,
           then the translation composed after it, each row by row as POV-Ray multiplies */
        for (int r = 0; r < 3; r++) {
            me->pov_inv[r][0] = u[r];
            me->pov_inv[r][1] = v[r];
            me->pov_inv[r][2] = w[r];
        }
        for (int c = 0; c < 3; c++) {
            double t = -o[0] * me->pov_inv[0][c] + -o[1] * me->pov_inv[1][c] +
                       -o[2] * me->pov_inv[2][c] + 0.0;
            if (moved)
                t = -a[0][3] * me->pov_inv[0][c] + -a[1][3] * me->pov_inv[1][c] +
                    -a[2][3] * me->pov_inv[2][c] + t;
            me->pov_inv[3][c] = t;
        }
        /* its normal: w through the inverse transpose, made unit again; the sign stays the
           loops' own (only the bits matter: shading faces it to the ray) */
        double nw[3] = {w[0], w[1], w[2]};
        pov_unit(nw);
        double s = nw[0] * me->n[0] + nw[1] * me->n[1] + nw[2] * me->n[2] < 0 ? -1.0 : 1.0;
        for (int c = 0; c < 3; c++)
            me->n[c] = s * nw[c];
        me->pov = true;
        me->pov_count = total;
    }
    csg_mem_free(j->mem, pt, total * sizeof *pt);
    return 0;
}

/* polygon3d: the loops (faces) in world space, their plane by Newell's method. */
static int build_polygon(Job *j)
{
    const CsgNode *n = j->n;
    Mesh *me = j->mesh;
    CsgArena *ar = &j->w->arena;
    size_t nidx = n->u.poly.nfaces ? n->u.poly.face_start[n->u.poly.nfaces] : 0;
    me->pts = csg_arena_alloc(ar, (nidx + 1) * sizeof *me->pts);
    me->loop_start = csg_arena_alloc(ar, (n->u.poly.nfaces + 1) * sizeof *me->loop_start);
    if (!me->pts || !me->loop_start)
        return -1;
    double nn[3] = {0, 0, 0};
    me->box = box_empty();
    for (size_t f = 0; f < n->u.poly.nfaces; f++) {
        uint32_t a = n->u.poly.face_start[f], e = n->u.poly.face_start[f + 1];
        me->loop_start[me->nloops++] = me->npts;
        for (uint32_t i = a; i < e; i++) {
            double *p = me->pts[me->npts++];
            memcpy(p, j->wp + 3 * (size_t)n->u.poly.indices[i], sizeof *me->pts);
            CsgBox pb = {{p[0], p[1], p[2]}, {p[0], p[1], p[2]}};
            box_extend(&me->box, &pb);
        }
        double ln[3];
        newell(j->wp, n->u.poly.indices + a, e - a, ln);
        for (int i = 0; i < 3; i++)
            nn[i] += ln[i];
    }
    me->loop_start[me->nloops] = me->npts;
    unit(nn);
    if (!(nn[0] != 0 || nn[1] != 0 || nn[2] != 0) || me->npts < 3)
        return 0;  /* no area: nothing to see */
    memcpy(me->n, nn, sizeof nn);
    me->d = 0;
    for (uint32_t i = 0; i < me->npts; i++)  /* the mean plane through the points */
        me->d += (nn[0] * me->pts[i][0] + nn[1] * me->pts[i][1] + nn[2] * me->pts[i][2]);
    me->d /= me->npts;
    int k = major_axis(nn);
    me->ax = (k + 1) % 3;
    me->ay = (k + 2) % 3;
    me->ntris = 1;  /* something to draw */
    /* the box a ray tests first grows as a mesh's triangle boxes do: POV-Ray's test counts a
       point on an edge in, and the slab test must not drop rays that round to just past it */
    double big = 0;
    for (int i = 0; i < 3; i++)
        big = fmax(big, fmax(fabs(me->box.lo[i]), fabs(me->box.hi[i])));
    double pad = CSG_EPS_BOX_PAD * (big > 1 ? big : 1.0);
    me->ray_box = me->box;
    for (int i = 0; i < 3; i++) {
        me->ray_box.lo[i] -= pad;
        me->ray_box.hi[i] += pad;
    }
    int rc = me->rule == CSG_RULE_EVENODD ? pov_polygon_frame(j) : 0;
    if (!me->pov)
        me->ray_box = me->box;  /* the plain test: its own box, as before */
    return rc;
}

static int mesh_build(Job *j)
{
    const CsgNode *n = j->n;
    Mesh *me = j->mesh;
    me->what = n->u.poly.polygon ? "polygon3d" : n->u.poly.import ? "import" : "polyhedron";
    me->node = n;
    me->polygon = n->u.poly.polygon;
    me->rule = n->u.poly.rule;
    me->topology = n->u.poly.topology;
    memcpy(me->bad_edge, n->u.poly.bad_edge, sizeof me->bad_edge);
    if (!me->polygon && me->topology == CSG_TOPO_UNKNOWN) {
        int tp = csg_mesh_check(n, j->mem, me->bad_edge);
        if (tp < 0)
            return -1;
        me->topology = tp;
    }
    me->surface = me->polygon || me->topology != CSG_TOPO_CLOSED;
    size_t np = n->u.poly.npoints;
    j->wp = csg_mem_realloc(j->mem, NULL, 0, (np ? np : 1) * 3 * sizeof *j->wp);
    if (!j->wp)
        return -1;
    for (size_t i = 0; i < np; i++)
        xform_point(j->m, n->u.poly.points + 3 * i, j->wp + 3 * i);
    return me->polygon ? build_polygon(j) : build_triangles(j);
}

int mesh_prim_from_node(CsgWorld *w, const CsgNode *n, const CsgMat4 *m, CsgPrim *p,
                        const char **err)
{
    (void)err;
    if (!(fabs(det3(m)) > 0) || !isfinite(det3(m)))
        return 0;  /* flattened away, as a quadric under a singular matrix */
    Mesh *me = csg_arena_alloc(&w->arena, sizeof *me);
    if (!me)
        return -1;
    Job j = {w, w->arena.mem, n, m, NULL, {w->arena.mem, NULL, 0, 0, false}, me};
    int rc = mesh_build(&j);
    csg_mem_free(j.mem, j.wp, (n->u.poly.npoints ? n->u.poly.npoints : 1) * 3 * sizeof *j.wp);
    csg_mem_free(j.mem, j.t.v, j.t.cap * sizeof *j.t.v);
    if (rc)
        return -1;
    if (me->ntris == 0)
        return 0;
    memset(p, 0, sizeof *p);
    p->mesh = me;
    p->box = me->box;
    p->bounded = true;
    p->volume = me->volume;
    return 1;
}

int csg_mesh_triangles(const CsgNode *n, CsgMem *mem, CsgMeshTris *out)
{
    memset(out, 0, sizeof *out);
    out->mem = mem;
    CsgMat4 id;
    csg_mat4_identity(&id);
    Mesh me;
    memset(&me, 0, sizeof me);
    Job j = {NULL, mem, n, &id, NULL, {mem, NULL, 0, 0, false}, &me};
    me.topology = n->u.poly.topology;
    if (me.topology == CSG_TOPO_UNKNOWN && (int)(me.topology = csg_mesh_check(n, mem, me.bad_edge)) < 0)
        return -1;
    me.surface = me.topology != CSG_TOPO_CLOSED;
    size_t np = n->u.poly.npoints, wb = (np ? np : 1) * 3 * sizeof *j.wp;
    if (!(j.wp = csg_mem_realloc(mem, NULL, 0, wb)))
        return -1;
    memcpy(j.wp, n->u.poly.points, np * 3 * sizeof *j.wp);
    int rc = make_triangles(&j);
    bool smooth = n->u.poly.normals || n->u.poly.crease > 0;
    double (*cn)[3][3] = NULL;
    if (!rc && smooth && j.t.count &&
        !(cn = csg_mem_realloc(mem, NULL, 0, j.t.count * sizeof *cn)))
        rc = -1;
    if (!rc && cn) {
        if (n->u.poly.normals)
            given_normals(&j, cn);
        else
            rc = crease_normals(&j, cn);
    }
    /* a corner that is not finite: the triangle is left out, as the world leaves it out */
    size_t kept = 0, ncn = j.t.count;
    for (size_t t = 0; !rc && t < j.t.count; t++) {
        bool finite = true;
        for (int k = 0; k < 3; k++)
            for (int a = 0; a < 3; a++)
                finite &= isfinite(j.wp[3 * (size_t)j.t.v[t][k] + (size_t)a]) != 0;
        if (!finite)
            continue;
        memmove(j.t.v[kept], j.t.v[t], sizeof *j.t.v);
        if (cn)
            memmove(cn[kept], cn[t], sizeof *cn);
        kept++;
    }
    if (!rc) {
        out->dropped = j.t.count - kept;
        j.t.count = kept;
    }
    csg_mem_free(mem, j.wp, wb);
    if (rc) {
        csg_mem_free(mem, cn, cn ? ncn * sizeof *cn : 0);
        csg_mem_free(mem, j.t.v, j.t.cap * sizeof *j.t.v);
        return -1;
    }
    if (cn && kept < ncn) {  /* the normals' block keeps the size it was allocated with */
        double (*c2)[3][3] = kept ? csg_mem_realloc(mem, NULL, 0, kept * sizeof *c2) : NULL;
        if (kept && !c2) {
            csg_mem_free(mem, cn, ncn * sizeof *cn);
            csg_mem_free(mem, j.t.v, j.t.cap * sizeof *j.t.v);
            return -1;
        }
        if (kept)
            memcpy(c2, cn, kept * sizeof *c2);
        csg_mem_free(mem, cn, ncn * sizeof *cn);
        cn = c2;
    }
    out->v = j.t.v;
    out->count = j.t.count;
    out->cap = j.t.cap;
    out->normals = cn;
    return 0;
}

void csg_mesh_triangles_free(CsgMeshTris *t)
{
    csg_mem_free(t->mem, t->normals, t->normals ? t->count * sizeof *t->normals : 0);
    csg_mem_free(t->mem, t->v, t->cap * sizeof *t->v);
    memset(t, 0, sizeof *t);
}

/* ---- the surfaces in the world ----------------------------------------------------------- */

static const char *op_name(WNodeKind k)
{
    return k == WN_INTERSECTION ? "intersection()" : "difference()";
}

/* Walks the tree: surfaces go to the world's list; one under an intersection or difference
 * (op, or WN_UNION for none) is an error. */
static int visit(CsgWorld *w, const WNode *n, WNodeKind op, const char **err)
{
    if (n->kind == WN_MESH) {
        const Mesh *me = n->prim->mesh;
        if (!me->surface)
            return 0;
        if (op != WN_UNION && !*err) {
            if (me->holed)
                snprintf(w->msg, sizeof w->msg, "%s has a point that is not a finite number: "
                         "without the triangles at it, it is no closed solid and cannot be "
                         "used in %s", me->what, op_name(op));
            else if (me->polygon)
                snprintf(w->msg, sizeof w->msg, "%s is a surface, not a solid: it cannot be "
                         "used in %s", me->what, op_name(op));
            else
                snprintf(w->msg, sizeof w->msg, "%s is not a closed solid (edge %u -> %u %s): "
                         "it cannot be used in %s", me->what, (unsigned)me->bad_edge[0],
                         (unsigned)me->bad_edge[1], csg_topology_text(me->topology),
                         op_name(op));
            w->error_at = me->node;
            *err = w->msg;
        }
        if (!me->polygon && !me->holed)  /* a hole: build_prim has warned of it */
            world_warn(w, me->node, "%s is not a closed solid (edge %u -> %u %s): it is drawn "
                       "as a surface", me->what, (unsigned)me->bad_edge[0],
                       (unsigned)me->bad_edge[1], csg_topology_text(me->topology));
        MeshSurface *s = csg_arena_alloc(&w->arena, sizeof *s);
        if (!s)
            return -1;
        s->prim = n->prim;
        s->next = w->surfaces;
        w->surfaces = s;
        return 0;
    }
    if (n->kind == WN_PRIM)
        return 0;
    WNodeKind inner = n->kind == WN_UNION ? op : n->kind;
    for (uint32_t i = 0; i < n->count; i++)
        if (visit(w, n->kids[i], inner, err))
            return -1;
    return 0;
}

int mesh_world_finish(CsgWorld *w, const char **err)
{
    return w->root ? visit(w, w->root, WN_UNION, err) : 0;
}

const char *csg_world_warning(const CsgWorld *w, size_t i, size_t *count,
                              const CsgNode **where)
{
    const WorldWarning *e = i < w->nkinds ? &w->warnings[i] : NULL;
    *count = e ? e->count : 0;
    if (where)
        *where = e ? e->at : NULL;
    return e ? e->text : NULL;
}

const CsgNode *csg_world_error_at(const CsgWorld *w)
{
    return w->error_at;
}
