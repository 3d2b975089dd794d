/* meshray.c - ray queries on meshes and polygons (mesh.h): the watertight ray-triangle test,
 * the ray-polygon test, a closed mesh's intervals from its sorted hits, its inside, the
 * normals at a hit (flat or interpolated), and the surfaces' first hit and shadow test. */
#include "mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- ray-triangle ------------------------------------------------------------------------
 * Woop, Benthin and Wald, "Watertight ray/triangle intersection" (2013), in double precision:
 * the ray is sheared onto the z axis, so the test is a 2D point-in-triangle at the origin
 * through three edge functions (signed areas) U, V, W.  A shared edge's function is computed
 * from the same two projected corners in both triangles, so it is exactly the negation of
 * the neighbour's, and its sign is exact (difference_of_products): no ray passes between
 * them, and around a vertex the signs describe one consistent arrangement of the projected
 * corners, so no ray slips through a fan either.  A ray exactly on an edge (function zero)
 * is given to the side it would fall on if moved by (-e, -e^2) (simulation of simplicity),
 * flipped for faces that look away: a crossing is counted once, a grazing touch twice or
 * never. */

void tri_ray_init(TriRay *q, const CsgRay *r)
{
    memcpy(q->o, r->o, sizeof q->o);
    int kz = 0;
    for (int i = 1; i < 3; i++)
        if (fabs(r->d[i]) > fabs(r->d[kz]))
            kz = i;
    q->ok = r->d[kz] != 0.0;
    int kx = (kz + 1) % 3, ky = (kx + 1) % 3;
    if (r->d[kz] < 0) {
        int t = kx;
        kx = ky;
        ky = t;
    }
    q->kx = kx;
    q->ky = ky;
    q->kz = kz;
    double dz = q->ok ? r->d[kz] : 1.0;
    q->sx = r->d[kx] / dz;
    q->sy = r->d[ky] / dz;
    q->sz = 1.0 / dz;
}

/* Whether a point exactly on the edge from (ax, ay) to (bx, by) lies on its left once moved
 * by (-e, -e^2): true for one direction of every non-degenerate edge, false for the other,
 * and the same infinitesimal move for every edge, so a vertex goes to one triangle. */
static bool top_left(double ax, double ay, double bx, double by)
{
    double ex = bx - ax, ey = by - ay;
    return ey > 0 || (ey == 0 && ex < 0);
}

/* a b - c d with its sign exact: the rounded difference when it is clearly larger than its
 * rounding error, else Kahan's fused difference of products, whose error is within 1.5 ulp
 * of the result (so an exact zero stays zero and no sign flips). */
static double difference_of_products(double a, double b, double c, double d)
{
    double ab = a * b, cd = c * d, r = ab - cd;
    if (fabs(r) > CSG_EPS_DOP * (fabs(ab) + fabs(cd)))
        return r;
    double e = fma(-c, d, cd);
    return fma(a, b, -cd) + e;
}

/* e belongs to the triangle (orientation s = +1 or -1) if s e > 0, or e is zero and the
 * edge is on this side by the rule. */
static bool edge_in(double e, double s, bool tl)
{
    return e * s > 0 || (e == 0 && (tl != (s < 0)));
}

int tri_hit(const TriRay *q, const MeshTri *tr, double *t, double b[3])
{
    if (!q->ok)
        return 0;
    double x[3], y[3], z[3];
    for (int k = 0; k < 3; k++) {
        double ax = tr->p[k][q->kx] - q->o[q->kx];
        double ay = tr->p[k][q->ky] - q->o[q->ky];
        double az = tr->p[k][q->kz] - q->o[q->kz];
        x[k] = ax - q->sx * az;
        y[k] = ay - q->sy * az;
        z[k] = q->sz * az;
    }
    double u = difference_of_products(x[2], y[1], y[2], x[1]);  /* edge 1 -> 2, corner 0 */
    double v = difference_of_products(x[0], y[2], y[0], x[2]);  /* edge 2 -> 0, corner 1 */
    double w = difference_of_products(x[1], y[0], y[1], x[0]);  /* edge 0 -> 1, corner 2 */
    double det = u + v + w;
    if (det == 0.0)
        return 0;  /* seen edge-on: the neighbours own every crossing */
    double s = det > 0 ? 1.0 : -1.0;
    if (!edge_in(u, s, top_left(x[1], y[1], x[2], y[2])) ||
        !edge_in(v, s, top_left(x[2], y[2], x[0], y[0])) ||
        !edge_in(w, s, top_left(x[0], y[0], x[1], y[1])))
        return 0;
    *t = (u * z[0] + v * z[1] + w * z[2]) / det;
    if (b) {
        b[0] = u / det;
        b[1] = v / det;
        b[2] = w / det;
    }
    return det > 0 ? 1 : -1;  /* det > 0: the face looks at the ray, the ray enters */
}

/* ---- ray-polygon -------------------------------------------------------------------------
 * The plane, then the point in 2D on the two axes other than the normal's largest: crossings
 * of the +u half-line with every edge of every loop, counted (even-odd) or signed (non-zero
 * winding).  A zero-length edge (a repeated point) crosses nothing; collinear points are
 * ordinary edges. */

bool polygon_contains(const Mesh *m, double u, double v)
{
    int wind = 0, cross = 0;
    for (uint32_t l = 0; l < m->nloops; l++) {
        uint32_t a = m->loop_start[l], e = m->loop_start[l + 1];
        for (uint32_t i = a; i < e; i++) {
            const double *p = m->pts[i], *q = m->pts[i + 1 < e ? i + 1 : a];
            double pu = p[m->ax], pv = p[m->ay], qu = q[m->ax], qv = q[m->ay];
            bool up = pv <= v && qv > v, down = qv <= v && pv > v;  /* half-open in v */
            if (!up && !down)
                continue;
            double side = (qu - pu) * (v - pv) - (u - pu) * (qv - pv);  /* > 0: point left */
            if (up && side > 0) {
                wind++;
                cross++;
            } else if (down && side < 0) {
                wind--;
                cross++;
            }
        }
    }
    return m->rule == CSG_RULE_NONZERO ? wind != 0 : (cross & 1) != 0;
}

/* POV-Ray's test of a point (x, y) in the plane of its polygon: Haines's crossings of the
 * +x half-line, a vertex counting as above when y >= its, a point on an edge counting in;
 * the points run as one list, a loop closing when a point repeats the loop's first. */
static bool pov_in_polygon(const Mesh *m, double x, double y)
{
    double (*pt)[2] = m->pov_uv;
    uint32_t n = m->pov_count, i = 1;
    const double *a = pt[0], *b = pt[1], *first = a;
    bool fa = a[1] >= y, inside = false;
    while (i < n) {
        bool fb = b[1] >= y;
        if (fa != fb && ((b[1] - y) * (a[0] - b[0]) >= (b[0] - x) * (a[1] - b[1])) == fb)
            inside = !inside;
        if (i + 2 < n && b[0] == first[0] && b[1] == first[1]) {
            a = pt[++i];
            b = pt[++i];
            fa = a[1] >= y;
            first = a;
        } else {
            a = b;
            if (++i < n)
                b = pt[i];
            fa = fb;
        }
    }
    return inside;
}

/* The ray into POV-Ray's frame of the polygon, made unit there; the plane z = 0; the point
 * in 2D; t back in world units along r. */
static bool pov_polygon_hit(const Mesh *m, const CsgRay *r, double tmin, double tmax,
                            double *t)
{
    const double (*inv)[3] = m->pov_inv;
    double p[3], d[3];
    for (int c = 0; c < 3; c++) {
        p[c] = r->o[0] * inv[0][c] + r->o[1] * inv[1][c] + r->o[2] * inv[2][c] + inv[3][c];
        d[c] = r->d[0] * inv[0][c] + r->d[1] * inv[1][c] + r->d[2] * inv[2][c];
    }
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), k = 1.0 / len;
    for (int c = 0; c < 3; c++)
        d[c] *= k;
    if (fabs(d[2]) < CSG_POV_POLY_EPS)
        return false;
    double depth = -p[2] / d[2];
    if (depth < CSG_POV_POLY_DEPTH || depth > CSG_POV_MAX_DISTANCE)
        return false;
    if (!pov_in_polygon(m, p[0] + depth * d[0], p[1] + depth * d[1]))
        return false;
    double th = depth / len;
    if (!(th > tmin && th < tmax))
        return false;
    *t = th;
    return true;
}

bool polygon_hit(const Mesh *m, const CsgRay *r, double tmin, double tmax, double *t)
{
    if (m->pov)
        return pov_polygon_hit(m, r, tmin, tmax, t);
    double nd = m->n[0] * r->d[0] + m->n[1] * r->d[1] + m->n[2] * r->d[2];
    double dl = sqrt(r->d[0] * r->d[0] + r->d[1] * r->d[1] + r->d[2] * r->d[2]);
    if (!(fabs(nd) > CSG_EPS_PARALLEL * dl))
        return false;  /* parallel to the plane */
    double no = m->n[0] * r->o[0] + m->n[1] * r->o[1] + m->n[2] * r->o[2];
    double th = (m->d - no) / nd;
    if (!(th > tmin && th < tmax))
        return false;  /* behind the origin, or past the window */
    double p[3];
    for (int i = 0; i < 3; i++)
        p[i] = r->o[i] + th * r->d[i];
    if (!polygon_contains(m, p[m->ax], p[m->ay]))
        return false;
    *t = th;
    return true;
}

/* ---- BVH walks --------------------------------------------------------------------------- */

enum { MESH_STACK = 128 };  /* above the BVH's depth bound (bvh.c's SAH_DEPTH + log2 n) */

/* Calls hit_fn for every triangle crossing of r in leaves whose box r meets within
 * (tmin, *tmax); *tmax may shrink as the walk goes (the nearest-hit search).  A non-zero
 * return from hit_fn stops the walk and is returned. */
typedef int (*HitFn)(void *ctx, uint32_t tri, double t, int sign);
static int walk(const Mesh *m, const KRay *r, const TriRay *q, double tmin, double *tmax,
                CsgStats *st, HitFn fn, void *ctx)
{
    const Bvh *bvh = m->bvh;
    if (!bvh || !bvh->nnodes)
        return 0;
    uint32_t stack[MESH_STACK];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const BvhNode *b = &bvh->nodes[stack[--top]];
        double t0, t1;
        st->box_tests++;
        if (!bvh_node_hit(b, r, &t0, &t1) || t1 < tmin || t0 > *tmax)
            continue;
        if (b->count == 0) {
            stack[top++] = b->first + 1;
            stack[top++] = b->first;
            continue;
        }
        for (uint32_t i = b->first; i < b->first + b->count; i++) {
            double t;
            st->prim_tests++;
            int sg = tri_hit(q, &m->tris[i], &t, NULL);
            int rc;
            if (sg && (rc = fn(ctx, i, t, sg)))
                return rc;
        }
    }
    return 0;
}

/* ---- a closed mesh's intervals ------------------------------------------------------------ */

typedef struct Collect {
    CsgScratch *s;
    size_t base, n;         /* hits at s->buf[base .. base+n), kept in .in; .out.t = sign */
    const CsgPrim *prim;
    bool oom;
} Collect;


static int collect_hit(void *vctx, uint32_t tri, double t, int sign)
{
    Collect *c = vctx;
    if (scratch_room(c->s, c->base + c->n + 1)) {
        c->oom = true;
        return 1;
    }
    CsgInterval *h = &c->s->buf[c->base + c->n++];
    memset(h, 0, sizeof *h);
    h->in.t = t;
    h->in.prim = c->prim;
    h->in.tri = tri;
    h->out.t = sign;
    return 0;
}

static int by_t(const void *a, const void *b)
{
    double x = ((const CsgInterval *)a)->in.t, y = ((const CsgInterval *)b)->in.t;
    return x < y ? -1 : x > y;
}

static void sort_hits(CsgInterval *h, size_t n)
{
    if (n > 16) {
        qsort(h, n, sizeof *h, by_t);
        return;
    }
    for (size_t i = 1; i < n; i++) {  /* the usual case: a few hits */
        CsgInterval x = h[i];
        size_t j = i;
        for (; j > 0 && h[j - 1].in.t > x.in.t; j--)
            h[j] = h[j - 1];
        h[j] = x;
    }
}

/* Hits sorted along the line, each +1 (in) or -1 (out): the solid is where the running sum
 * (the winding number, 0 at -inf for a bounded mesh) is positive.  Intervals are written
 * over the hits, which they never outrun; an exit and a re-entry at the same t join. */
static size_t hits_to_spans(CsgInterval *h, size_t n)
{
    int wind = 0;
    size_t k = 0;
    CsgEnd in = {0};
    for (size_t i = 0; i < n; i++) {
        CsgEnd e = h[i].in;
        int was = wind;
        wind += h[i].out.t > 0 ? 1 : -1;
        if (was <= 0 && wind > 0) {
            in = e;
        } else if (was > 0 && wind <= 0) {
            if (k > 0 && !(h[k - 1].out.t < in.t)) {
                h[k - 1].out = e;  /* touching pieces: one interval */
            } else if (in.t < e.t) {
                h[k].in = in;
                h[k].out = e;
                k++;
            }
        }
    }
    return k;  /* an interval left open (a leaky mesh) is dropped */
}

int mesh_spans(const CsgPrim *p, const KRay *r, CsgScratch *s, CsgStats *st, size_t *count)
{
    const Mesh *m = p->mesh;
    *count = 0;
    if (m->surface)
        return 0;
    TriRay q;
    tri_ray_init(&q, &r->r);
    Collect c = {s, s->top, 0, p, false};
    double tmax = CSG_INF;
    walk(m, r, &q, -CSG_INF, &tmax, st, collect_hit, &c);
    if (c.oom)
        return -1;
    CsgInterval *h = s->buf + s->top;
    sort_hits(h, c.n);
    *count = hits_to_spans(h, c.n);
    s->top += *count;
    return 0;
}

/* ---- inside ------------------------------------------------------------------------------ */

typedef struct Wind { int sum; } Wind;

static int wind_hit(void *vctx, uint32_t tri, double t, int sign)
{
    (void)tri;
    if (t > 0)
        ((Wind *)vctx)->sum -= sign;  /* leaving ahead of x: x is inside that shell */
    return 0;
}

bool mesh_inside(const Mesh *m, const double x[3])
{
    if (m->surface)
        return false;
    for (int i = 0; i < 3; i++)
        if (!(x[i] >= m->box.lo[i] && x[i] <= m->box.hi[i]))
            return false;
    /* a direction along no axis or diagonal, so rays from lattice points miss edges */
    CsgRay r = {{x[0], x[1], x[2]}, {0.5773502691896258, 0.5773502691896257, 0.577350269189626}};
    KRay kr;
    kray_init(&kr, &r);
    TriRay q;
    tri_ray_init(&q, &r);
    Wind w = {0};
    CsgStats st = {0};
    double tmax = CSG_INF;
    walk(m, &kr, &q, 0.0, &tmax, &st, wind_hit, &w);
    return w.sum > 0;
}

/* ---- normals ----------------------------------------------------------------------------- */

static void cross3(const double a[3], const double b[3], double out[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static void face_normal(const MeshTri *tr, double n[3])
{
    double e1[3], e2[3];
    for (int i = 0; i < 3; i++) {
        e1[i] = tr->p[1][i] - tr->p[0][i];
        e2[i] = tr->p[2][i] - tr->p[0][i];
    }
    cross3(e1, e2, n);
}

/* Barycentric weights of x (on the triangle's plane) from signed areas on the projection
 * that keeps the most of the triangle's area. */
static void barycentric(const MeshTri *tr, const double fn[3], const double x[3], double b[3])
{
    int k = fabs(fn[0]) > fabs(fn[1]) ? (fabs(fn[0]) > fabs(fn[2]) ? 0 : 2)
                                      : (fabs(fn[1]) > fabs(fn[2]) ? 1 : 2);
    int a = (k + 1) % 3, c = (k + 2) % 3;
    double area = 0;
    for (int i = 0; i < 3; i++) {
        const double *p = tr->p[(i + 1) % 3], *q = tr->p[(i + 2) % 3];
        b[i] = (p[a] - x[a]) * (q[c] - x[c]) - (q[a] - x[a]) * (p[c] - x[c]);
        area += b[i];
    }
    for (int i = 0; i < 3; i++)
        b[i] = area != 0 ? b[i] / area : 1.0 / 3.0;
}

void mesh_end_normal(const CsgEnd *e, const double x[3], double n[3])
{
    const Mesh *m = e->prim->mesh;
    if (m->polygon) {
        memcpy(n, m->n, sizeof m->n);
    } else {
        const MeshTri *tr = &m->tris[e->tri];
        face_normal(tr, n);
        if (m->cn) {
            double b[3];
            barycentric(tr, n, x, b);
            double l[3];
            for (int i = 0; i < 3; i++)
                l[i] = b[0] * m->cn[e->tri][0][i] + b[1] * m->cn[e->tri][1][i] +
                       b[2] * m->cn[e->tri][2][i];
            for (int i = 0; i < 3; i++)
                n[i] = m->cn_local ? m->nt[i][0] * l[0] + m->nt[i][1] * l[1] + m->nt[i][2] * l[2]
                                   : l[i];
        }
    }
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double s = (e->flip ? -1.0 : 1.0) / (len > 0 ? len : 1.0);
    for (int i = 0; i < 3; i++)
        n[i] *= s;
}

/* ---- surfaces ---------------------------------------------------------------------------- */

typedef struct Nearest { double tmin, *tmax; uint32_t tri; bool any; } Nearest;

static int nearest_hit(void *vctx, uint32_t tri, double t, int sign)
{
    (void)sign;
    Nearest *c = vctx;
    if (t > c->tmin && t < *c->tmax) {
        *c->tmax = t;
        c->tri = tri;
        c->any = true;
    }
    return 0;
}

static int any_hit(void *vctx, uint32_t tri, double t, int sign)
{
    (void)tri;
    (void)sign;
    const Nearest *c = vctx;
    return t > c->tmin && t < *c->tmax;
}

/* The nearest crossing of one surface in (tmin, *tmax): shrinks *tmax, fills the end. */
static bool surface_hit(const CsgPrim *p, const KRay *kr, const TriRay *q, double tmin,
                        double *tmax, CsgStats *st, bool any, CsgEnd *hit)
{
    const Mesh *m = p->mesh;
    double t0, t1;
    st->box_tests++;
    if (!box_hit(m->polygon ? &m->ray_box : &m->box, kr, &t0, &t1) || t1 < tmin ||
        t0 > *tmax)
        return false;
    Nearest c = {tmin, tmax, 0, false};
    if (m->polygon) {
        double t;
        st->prim_tests++;
        if (!polygon_hit(m, &kr->r, tmin, *tmax, &t))
            return false;
        *tmax = t;
        c.any = true;
    } else if (any) {
        return walk(m, kr, q, tmin, tmax, st, any_hit, &c) != 0;
    } else {
        walk(m, kr, q, tmin, tmax, st, nearest_hit, &c);
    }
    if (c.any && hit) {
        memset(hit, 0, sizeof *hit);
        hit->t = *tmax;
        hit->prim = p;
        hit->tri = c.tri;
    }
    return c.any;
}

bool mesh_surfaces_first_hit(const CsgWorld *w, const CsgRay *r, double tmin, double tmax,
                             CsgStats *st, CsgEnd *hit)
{
    if (!w->surfaces)
        return false;
    KRay kr;
    kray_init(&kr, r);
    TriRay q;
    tri_ray_init(&q, r);
    bool got = false;
    for (const MeshSurface *s = w->surfaces; s; s = s->next)
        got |= surface_hit(s->prim, &kr, &q, tmin, &tmax, st, false, hit);
    return got;
}

bool mesh_surfaces_occluded(const CsgWorld *w, const CsgRay *r, double tmin, double tmax,
                            CsgStats *st)
{
    if (!w->surfaces)
        return false;
    KRay kr;
    kray_init(&kr, r);
    TriRay q;
    tri_ray_init(&q, r);
    for (const MeshSurface *s = w->surfaces; s; s = s->next) {
        double tm = tmax;
        if (surface_hit(s->prim, &kr, &q, tmin, &tm, st, true, NULL))
            return true;
    }
    return false;
}
