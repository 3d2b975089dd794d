/* prim.c - primitives: each solid of the scene model as a quadric clipped by half-spaces in
 * world space, its closed-form ray intervals, its inside test, normals and bounds.
 * The transform is folded in once (Q' = M^-T Q M^-1, h' = M^-T h): rays are never moved. */
#include "kernel.h"
#include "mesh.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <string.h>

/* ---- local descriptions ------------------------------------------------------------------ */

typedef struct Local {
    bool has_quadric;
    double Q[4][4];
    int nplanes;
    double plane[PRIM_MAX_PLANES][4];
    unsigned invisible;
    double lo[3], hi[3];   /* local bounds; infinite where unbounded */
    double volume;         /* local volume in closed form; NaN where there is none */
    bool ellipsoid;        /* Q is diag(1/a^2, 1/b^2, 1/c^2, -1): exact world bounds */
    double radii[3];
} Local;

static void add_plane(Local *l, double a, double b, double c, double d)
{
    double *h = l->plane[l->nplanes++];
    h[0] = a;
    h[1] = b;
    h[2] = c;
    h[3] = d;
}

/* z between z0 and z1 (either may be infinite: no plane). */
static void add_slab_z(Local *l, double z0, double z1)
{
    if (isfinite(z0))
        add_plane(l, 0, 0, -1, z0);   /* -z + z0 <= 0 */
    if (isfinite(z1))
        add_plane(l, 0, 0, 1, -z1);   /*  z - z1 <= 0 */
    l->lo[2] = z0;
    l->hi[2] = z1;
}

static void set_xy(Local *l, double r)
{
    l->lo[0] = l->lo[1] = -r;
    l->hi[0] = l->hi[1] = r;
}

static bool local_cube(const CsgNode *n, Local *l)
{
    const double *s = n->u.cube.size;
    if (!(s[0] > 0 && s[1] > 0 && s[2] > 0))
        return false;
    for (int i = 0; i < 3; i++) {
        double lo = n->u.cube.center ? -s[i] / 2 : 0.0, hi = lo + s[i];
        double e[3] = {0, 0, 0};
        e[i] = 1;
        add_plane(l, -e[0], -e[1], -e[2], lo);
        add_plane(l, e[0], e[1], e[2], -hi);
        l->lo[i] = lo;
        l->hi[i] = hi;
    }
    l->volume = s[0] * s[1] * s[2];
    return true;
}

static void diag_quadric(Local *l, double a, double b, double c, double d)
{
    l->has_quadric = true;
    l->Q[0][0] = a;
    l->Q[1][1] = b;
    l->Q[2][2] = c;
    l->Q[3][3] = d;
}

static bool local_ellipsoid(const double r[3], Local *l)
{
    if (!(r[0] > 0 && r[1] > 0 && r[2] > 0))
        return false;
    diag_quadric(l, 1 / (r[0] * r[0]), 1 / (r[1] * r[1]), 1 / (r[2] * r[2]), -1);
    for (int i = 0; i < 3; i++) {
        l->lo[i] = -r[i];
        l->hi[i] = r[i];
        l->radii[i] = r[i];
    }
    l->ellipsoid = true;
    l->volume = 4.0 / 3.0 * M_PI * r[0] * r[1] * r[2];
    return true;
}

/* A frustum along +z: x^2 + y^2 <= (r1 + k z)^2 with k = (r2 - r1)/h, between its caps. */
static bool local_cylinder(const CsgNode *n, Local *l)
{
    double h = n->u.cylinder.h, r1 = n->u.cylinder.r1, r2 = n->u.cylinder.r2;
    if (!(h > 0) || !(r1 >= 0) || !(r2 >= 0) || (r1 == 0 && r2 == 0))
        return false;
    double z0 = n->u.cylinder.center ? -h / 2 : 0.0;
    double k = isfinite(h) ? (r2 - r1) / h : 0.0;
    double r0 = r1 - k * z0;              /* radius at z = 0 */
    l->has_quadric = true;
    l->Q[0][0] = l->Q[1][1] = 1;
    l->Q[2][2] = -k * k;
    l->Q[2][3] = l->Q[3][2] = -r0 * k;
    l->Q[3][3] = -r0 * r0;
    add_slab_z(l, z0, z0 + h);
    if (n->u.cylinder.open)
        l->invisible = ((1u << l->nplanes) - 1) << 1;  /* the caps: planes 0.. */
    set_xy(l, r1 > r2 ? r1 : r2);
    l->volume = M_PI * h * (r1 * r1 + r1 * r2 + r2 * r2) / 3.0;  /* a frustum */
    return true;
}

/* x^2 + y^2 <= (r^2/h) z, capped at z = h unless unbounded. */
static bool local_paraboloid(const CsgNode *n, Local *l)
{
    double r = n->u.paraboloid.r, h = n->u.paraboloid.h;
    if (!(r > 0) || !(h > 0) || !isfinite(h))
        return false;
    l->has_quadric = true;
    l->Q[0][0] = l->Q[1][1] = 1;
    l->Q[2][3] = l->Q[3][2] = -r * r / h / 2;
    if (n->u.paraboloid.bounded) {
        add_plane(l, 0, 0, 1, -h);
        set_xy(l, r);
        l->lo[2] = 0;
        l->hi[2] = h;
        l->volume = M_PI * r * r * h / 2.0;
    }
    return true;
}

/* One sheet: (x^2+y^2)/r^2 - z^2/c^2 <= 1; two sheets: z^2/c^2 - (x^2+y^2)/r^2 >= 1. */
static bool local_hyperboloid(const CsgNode *n, Local *l)
{
    double r = n->u.hyperboloid.r, c = n->u.hyperboloid.c, h = n->u.hyperboloid.h;
    if (!(r > 0) || !(c > 0))
        return false;
    bool two = n->u.hyperboloid.sheets == 2;
    double zc = n->u.hyperboloid.center || !isfinite(h) ? 0.0 : h / 2;  /* waist height */
    l->has_quadric = true;
    l->Q[0][0] = l->Q[1][1] = 1 / (r * r);
    l->Q[2][2] = -1 / (c * c);
    l->Q[2][3] = l->Q[3][2] = zc / (c * c);
    l->Q[3][3] = -zc * zc / (c * c) + (two ? 1.0 : -1.0);
    if (n->u.hyperboloid.bounded && isfinite(h)) {
        if (!(h > 0))
            return false;
        add_slab_z(l, zc - h / 2, zc + h / 2);
        double e = h / 2 / c;
        double rmax = two ? r * sqrt(e * e > 1 ? e * e - 1 : 0) : r * sqrt(1 + e * e);
        set_xy(l, rmax);
        /* the integral of pi rho(z)^2 over the slab */
        double hh = h / 2;
        l->volume = two ? (hh > c ? 2 * M_PI * r * r * (hh * hh * hh / (3 * c * c) - hh + 2 * c / 3)
                                  : 0.0)
                        : M_PI * r * r * (h + h * h * h / (12 * c * c));
    }
    return true;
}

static bool local_quadric(const double *q, Local *l)
{
    l->has_quadric = true;
    double A = q[0], B = q[1], C = q[2], D = q[3], E = q[4], F = q[5];
    double G = q[6], H = q[7], I = q[8], J = q[9];
    double m[4][4] = {{A, D / 2, E / 2, G / 2}, {D / 2, B, F / 2, H / 2},
                      {E / 2, F / 2, C, I / 2}, {G / 2, H / 2, I / 2, J}};
    memcpy(l->Q, m, sizeof m);
    return true;
}

static bool local_of(const CsgNode *n, Local *l, const char **err)
{
    (void)err;  /* every kind here compiles; polyhedra go through mesh.c */
    memset(l, 0, sizeof *l);
    l->volume = (double)NAN;
    for (int i = 0; i < 3; i++) {
        l->lo[i] = -CSG_INF;
        l->hi[i] = CSG_INF;
    }
    switch (n->kind) {
    case CSG_CUBE: return local_cube(n, l);
    case CSG_SPHERE: {
        double r[3] = {n->u.sphere.r, n->u.sphere.r, n->u.sphere.r};
        return local_ellipsoid(r, l);
    }
    case CSG_ELLIPSOID: return local_ellipsoid(n->u.ellipsoid.r, l);
    case CSG_CYLINDER: return local_cylinder(n, l);
    case CSG_PARABOLOID: return local_paraboloid(n, l);
    case CSG_HYPERBOLOID: return local_hyperboloid(n, l);
    case CSG_PLANE: {
        const double *v = n->u.plane.n;
        add_plane(l, v[0], v[1], v[2], -n->u.plane.d);
        return true;
    }
    case CSG_QUADRIC: return local_quadric(n->u.quadric.coef, l);
    default:
        return false;
    }
}

/* ---- transforms -------------------------------------------------------------------------- */

/* Inverse of an affine matrix; false if singular. */
bool prim_affine_inverse(const CsgMat4 *m, double inv[4][4])
{
    const double (*a)[4] = m->m;
    double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    if (!(fabs(det) > 0) || !isfinite(det))
        return false;
    double id = 1.0 / det;
    inv[0][0] = c00 * id;
    inv[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * id;
    inv[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * id;
    inv[1][0] = c01 * id;
    inv[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * id;
    inv[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * id;
    inv[2][0] = c02 * id;
    inv[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * id;
    inv[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * id;
    for (int i = 0; i < 3; i++)
        inv[i][3] = -(inv[i][0] * a[0][3] + inv[i][1] * a[1][3] + inv[i][2] * a[2][3]);
    inv[3][0] = inv[3][1] = inv[3][2] = 0;
    inv[3][3] = 1;
    return true;
}

static void world_box(const Local *l, const CsgMat4 *m, CsgBox *b)
{
    const double (*a)[4] = m->m;
    if (l->ellipsoid) {  /* exact: the extent along axis i is |row i of M diag(r)| */
        for (int i = 0; i < 3; i++) {
            double e = 0;
            for (int j = 0; j < 3; j++)
                e += (a[i][j] * l->radii[j]) * (a[i][j] * l->radii[j]);
            e = sqrt(e);
            b->lo[i] = a[i][3] - e;
            b->hi[i] = a[i][3] + e;
        }
        return;
    }
    for (int i = 0; i < 3; i++)
        if (!isfinite(l->lo[i]) || !isfinite(l->hi[i])) {
            *b = box_infinite();
            return;
        }
    *b = box_empty();
    for (int c = 0; c < 8; c++) {
        double p[3] = {c & 1 ? l->hi[0] : l->lo[0], c & 2 ? l->hi[1] : l->lo[1],
                       c & 4 ? l->hi[2] : l->lo[2]};
        for (int i = 0; i < 3; i++) {
            double w = a[i][0] * p[0] + a[i][1] * p[1] + a[i][2] * p[2] + a[i][3];
            if (w < b->lo[i]) b->lo[i] = w;
            if (w > b->hi[i]) b->hi[i] = w;
        }
    }
}

/* A sphere under a similarity transform becomes PK_SPHERE: its centre is where the local
 * origin goes, its radius the local one times the scale. */
static void sphere_fast_path(const Local *l, const CsgMat4 *m, CsgPrim *p)
{
    if (!l->ellipsoid || l->radii[0] != l->radii[1] || l->radii[0] != l->radii[2])
        return;
    const double (*a)[4] = m->m;
    double g[3][3];  /* L L^T */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            g[i][j] = a[i][0] * a[j][0] + a[i][1] * a[j][1] + a[i][2] * a[j][2];
    double s2 = (g[0][0] + g[1][1] + g[2][2]) / 3;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (fabs(g[i][j] - (i == j ? s2 : 0.0)) > CSG_EPS_SIMILAR * s2)
                return;
    p->kind = PK_SPHERE;
    for (int i = 0; i < 3; i++)
        p->center[i] = a[i][3];
    p->r2 = l->radii[0] * l->radii[0] * s2;
}

/* Six planes whose normals are exactly the world axes, one each way, make PK_BOX: the box
 * is then its own bounds, and the slab test finds its intervals. */
static void box_fast_path(CsgPrim *p)
{
    if (p->has_quadric || p->nplanes != 6)
        return;
    int seen = 0;
    CsgBox b = box_empty();
    for (int k = 0; k < 6; k++) {
        const double *h = p->plane[k];
        int axis = h[0] != 0 ? 0 : h[1] != 0 ? 1 : 2;
        int side = h[axis] > 0;  /* 0: the lo face (-e_i), 1: the hi face (+e_i) */
        if (fabs(h[axis]) != 1.0 || h[(axis + 1) % 3] != 0 || h[(axis + 2) % 3] != 0 ||
            (seen & (1 << (2 * axis + side))))
            return;
        seen |= 1 << (2 * axis + side);
        p->face[axis][side] = (uint8_t)(k + 1);
        if (side)
            b.hi[axis] = -h[3] / h[axis];
        else
            b.lo[axis] = h[3];
    }
    if (box_is_empty(&b))
        return;
    p->kind = PK_BOX;
    p->box = b;
}

/* A quadric without cross terms clipped by planes normal to world axes makes PK_AXIS. */
static void axis_fast_path(CsgPrim *p)
{
    if (p->kind != PK_GENERIC || !p->has_quadric)
        return;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (i != j && p->Q[i][j] != 0)
                return;
    for (int k = 0; k < p->nplanes; k++) {
        const double *h = p->plane[k];
        int ax = h[0] != 0 ? 0 : h[1] != 0 ? 1 : 2;
        if (fabs(h[ax]) != 1.0 || h[(ax + 1) % 3] != 0 || h[(ax + 2) % 3] != 0)
            return;
        p->pax[k] = (uint8_t)ax;
        p->pc[k] = -h[3] * h[ax];  /* the plane is x_ax = pc (h[ax] = +-1) */
    }
    p->kind = PK_AXIS;
    for (int i = 0; i < 3; i++) {
        p->bb[i] = p->box.lo[i];
        p->bb[3 + i] = p->box.hi[i];
    }
    p->slab = p->nplanes == 2 && p->pax[0] == p->pax[1] &&
              p->plane[0][p->pax[0]] == -p->plane[1][p->pax[1]];
}

bool prim_from_node(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, const char **err)
{
    Local l;
    double inv[4][4];
    if (!local_of(n, &l, err) || !prim_affine_inverse(m, inv))
        return false;
    memset(p, 0, sizeof *p);
    p->has_quadric = l.has_quadric;
    if (l.has_quadric) {
        double t[4][4];  /* Q M^-1 */
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double s = 0;
                for (int k = 0; k < 4; k++)
                    s += l.Q[i][k] * inv[k][j];
                t[i][j] = s;
            }
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) {
                double s = 0;
                for (int k = 0; k < 4; k++)
                    s += inv[k][i] * t[k][j];
                p->Q[i][j] = s;
            }
        for (int i = 0; i < 4; i++)  /* exact symmetry, whatever the rounding */
            for (int j = i + 1; j < 4; j++)
                p->Q[i][j] = p->Q[j][i] = (p->Q[i][j] + p->Q[j][i]) / 2;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                if (fabs(p->Q[i][j]) > p->qnorm)
                    p->qnorm = fabs(p->Q[i][j]);
        p->lin_eps = CSG_EPS_LINEAR * p->qnorm;
    }
    p->nplanes = l.nplanes;
    for (int k = 0; k < l.nplanes; k++) {
        double *h = p->plane[k];
        for (int j = 0; j < 4; j++)
            h[j] = inv[0][j] * l.plane[k][0] + inv[1][j] * l.plane[k][1] +
                   inv[2][j] * l.plane[k][2] + inv[3][j] * l.plane[k][3];
        double len = sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
        if (len > 0)  /* a positive scale leaves the half-space as it is */
            for (int j = 0; j < 4; j++)
                h[j] /= len;
    }
    p->invisible = l.invisible;
    world_box(&l, m, &p->box);
    p->bounded = true;
    for (int i = 0; i < 3; i++)
        p->bounded &= isfinite(p->box.lo[i]) && isfinite(p->box.hi[i]);
    const double (*a)[4] = m->m;
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    p->volume = l.volume * fabs(det);
    sphere_fast_path(&l, m, p);
    box_fast_path(p);
    axis_fast_path(p);
    return true;
}

/* ---- ray intervals ----------------------------------------------------------------------- */

/* The stable quadratic (see csg_solve_quadratic), inlined into the primitive tests. */
static inline int solve_quadratic(double a, double b, double c, double t[2])
{
    if (a == 0.0) {
        if (b == 0.0)
            return 0;
        t[0] = -c / (2 * b);
        return 1;
    }
    double disc = b * b - a * c;
    if (disc < 0)
        return 0;
    double q = -(b + copysign(sqrt(disc), b));
    if (q == 0.0) {  /* b = 0 and disc = 0: a double root at 0 */
        t[0] = t[1] = 0.0;
        return 2;
    }
    double r0 = q / a, r1 = c / q;
    t[0] = r0 < r1 ? r0 : r1;
    t[1] = r0 < r1 ? r1 : r0;
    return 2;
}

int csg_solve_quadratic(double a, double b, double c, double t[2])
{
    return solve_quadratic(a, b, c, t);
}

static inline CsgEnd end_at(double t, const CsgPrim *p, int surface)
{
    CsgEnd e;
    e.t = t;
    e.prim = isinf(t) ? NULL : p;
    e.surface = (uint8_t)surface;
    e.flip = 0;
    return e;
}

static inline double dot4(const double h[4], const double v[3], double w)
{
    return h[0] * v[0] + h[1] * v[1] + h[2] * v[2] + h[3] * w;
}

/* An end on p's quadric, or at infinity (no surface: prim NULL).  surface, flip and tri are
 * zeroed by one 8-byte store over them and the padding between (field by field, GCC
 * writes them in two). */
static inline void put_end(CsgEnd *e, double t, const CsgPrim *p)
{
    e->t = t;
    e->prim = fabs(t) < CSG_INF ? p : NULL;
    memset((char *)e + offsetof(CsgEnd, surface), 0, sizeof *e - offsetof(CsgEnd, surface));
}

/* The intervals where a t^2 + 2 b t + c <= 0 as pairs of ends q[2 i], q[2 i + 1] (at most
 * 2; infinite where unbounded), written plainly with branches: a within CSG_EPS_LINEAR of 0
 * is taken as 0 (2 b t + c <= 0, or a constant), a tangent touch has no volume. */
static inline int quadric_ends(const CsgPrim *p, double a, double b, double c, const KRay *kr,
                               double q[4])
{
    if (fabs(a) <= p->lin_eps * kr->dd)  /* lin_eps = CSG_EPS_LINEAR * qnorm */
        a = 0.0;
    double t[2];
    int n = solve_quadratic(a, b, c, t);
    if (a == 0.0) {
        if (n == 0) {  /* constant: inside everywhere or nowhere */
            if (c > 0)
                return 0;
            q[0] = -CSG_INF;
            q[1] = CSG_INF;
            return 1;
        }
        bool below = b > 0;  /* 2 b t + c <= 0 for t below the root */
        q[0] = below ? -CSG_INF : t[0];
        q[1] = below ? t[0] : CSG_INF;
        return 1;
    }
    if (a > 0) {
        if (n == 0 || !(t[0] < t[1]))
            return 0;  /* missed, or a tangent touch */
        q[0] = t[0];
        q[1] = t[1];
        return 1;
    }
    q[0] = -CSG_INF;
    if (n == 0 || !(t[0] < t[1])) {
        q[1] = CSG_INF;
        return 1;
    }
    q[1] = t[0];
    q[2] = t[1];
    q[3] = CSG_INF;
    return 2;
}

/* quadric_intervals_c where a is not clearly away from 0: the linear case, and a or the
 * threshold NaN (a ray with an infinite or NaN component).  Rare, so out of line. */
static int rare_intervals(const CsgPrim *p, double a, double b, double c, const KRay *kr,
                          CsgInterval out[2])
{
    double q[4];
    int n = quadric_ends(p, a, b, c, kr, q);
    for (int i = 0; i < n; i++) {
        out[i].in = end_at(q[2 * i], p, 0);
        out[i].out = end_at(q[2 * i + 1], p, 0);
    }
    return n;
}

/* The intervals where a t^2 + 2 b t + c <= 0 (p's quadric along a line), at most 2.  The
 * roots are the stable quadratic's (solve_quadratic).  The cases:
 *   a > 0: [t0, t1] on a hit, nothing on a miss (or a tangent touch: t0 = t1, no volume);
 *   a < 0: (-inf, t0] and [t1, +inf) on a hit, the whole line on a miss.
 * The test branches on the sign of a, which is known long before the roots, so a
 * mispredicted branch costs little, and the case a > 0 then writes one interval instead of
 * four ends (on random rays: 20% faster where a > 0 for 90% of them, 9% where for half).
 * Whether the roots make a hit is known only after sqrt and the divisions, so it is no
 * branch (mispredicted that late it costs more than all the arithmetic; so does a branch on
 * the discriminant's sign): a negative discriminant gives NaN roots (sqrt without errno)
 * that fail t0 < t1 like a miss or a tangent touch, and on a < 0 the second end is picked
 * by max against an infinity chosen by the outcome.  min and max are the x86 instructions'
 * rule, x < y ? x : y (x > y ? x : y); q = 0 (b = 0 and disc = 0, perhaps by underflow) is
 * a miss, as a double root at 0.  Only the first `count` intervals are written. */
static inline double min_x86(double x, double y) { return x < y ? x : y; }
static inline double max_x86(double x, double y) { return x > y ? x : y; }
/* Either infinity by an index: 0 gives -inf, 1 gives +inf. */
static const double signed_inf[2] = {-CSG_INF, CSG_INF};

KERNEL_INLINE int quadric_intervals_c(const CsgPrim *p, double a, double b, double c,
                                      const KRay *kr, CsgInterval out[2])
{
    if (!(fabs(a) > p->lin_eps * kr->dd))  /* the same product as quadric_ends' test */
        return rare_intervals(p, a, b, c, kr, out);
    double disc = b * b - a * c;
    double q = -(b + copysign(sqrt(disc), b));
    double r0 = q / a, r1 = c / q;
    double t0 = min_x86(r0, r1), t1 = max_x86(r0, r1);
    int hit = (fabs(q) > 0) & (t0 < t1);
    if (a > 0) {
        put_end(&out[0].in, t0, p);
        put_end(&out[0].out, t1, p);
        return hit;
    }
    put_end(&out[0].in, -CSG_INF, p);
    put_end(&out[0].out, max_x86(t0, signed_inf[1 - hit]), p);  /* a miss: +inf */
    put_end(&out[1].in, t1, p);
    put_end(&out[1].out, CSG_INF, p);
    return hit + 1;
}

/* a, b and c of the quadric along o + t d (d from kr): with u = Q3 d and v = Q3 o + g (Q3
 * the 3x3 part, g = Q[k][3]), a = u.d, b = v.d and c = v.o + w, w = g.o + J, each sum taken
 * left to right.  Straight-line code over the ten distinct entries (the loop form compiled
 * to twice the instructions). */
KERNEL_INLINE void quadric_abc_c(const CsgPrim *p, const double o[3], const KRay *kr,
                                 double *a, double *b, double *c)
{
    const double *d = kr->r.d;
    const double (*Q)[4] = p->Q;
    double A = Q[0][0], B = Q[1][1], C = Q[2][2], D = Q[0][1], E = Q[0][2], F = Q[1][2];
    double G = Q[0][3], H = Q[1][3], I = Q[2][3];
    double u0 = A * d[0] + D * d[1] + E * d[2];
    double u1 = D * d[0] + B * d[1] + F * d[2];
    double u2 = E * d[0] + F * d[1] + C * d[2];
    double v0 = A * o[0] + D * o[1] + E * o[2] + G;
    double v1 = D * o[0] + B * o[1] + F * o[2] + H;
    double v2 = E * o[0] + F * o[1] + C * o[2] + I;
    *a = u0 * d[0] + u1 * d[1] + u2 * d[2];
    *b = v0 * d[0] + v1 * d[1] + v2 * d[2];
    *c = v0 * o[0] + v1 * o[1] + v2 * o[2] + (G * o[0] + H * o[1] + I * o[2] + Q[3][3]);
}

static int quadric_spans_c(const CsgPrim *p, const double o[3], const KRay *kr,
                           CsgInterval out[2])
{
    double a, b, c;
    quadric_abc_c(p, o, kr, &a, &b, &c);
    return quadric_intervals_c(p, a, b, c, kr, out);
}

#if KERNEL_AVX
/* a, b and c with AVX, a whole row of Q at a time: lane j of U = sum_k Q[k][j] d_k is u0, u1,
 * u2 (and g.d), lane j of V = sum_k Q[k][j] o_k + Q[3][j] is v0, v1, v2 and w, so every lane
 * adds exactly the plain form's terms in its order and the roots are the same bits
 * (tests/unit/test_quadric.c checks both forms).  The test's speed follows its instruction
 * count, and this form has a third fewer than the plain one (half the products, and
 * three-operand instructions with no copies; the ends below compile to the same).  No FMA,
 * which would round differently.  One ray per call: the lanes hold one test's own sums. */
__attribute__((target("avx"))) static int quadric_spans_avx(const CsgPrim *p, const double o[3],
                                                            const KRay *kr, CsgInterval out[2])
{
    const double *d = kr->r.d;
    const double(*Q)[4] = p->Q;
    __m256d q0 = _mm256_loadu_pd(Q[0]), q1 = _mm256_loadu_pd(Q[1]);
    __m256d q2 = _mm256_loadu_pd(Q[2]), q3 = _mm256_loadu_pd(Q[3]);
    __m256d d0 = _mm256_broadcast_sd(&d[0]), d1 = _mm256_broadcast_sd(&d[1]);
    __m256d d2 = _mm256_broadcast_sd(&d[2]);
    __m256d U = q0 * d0 + q1 * d1 + q2 * d2;                     /* u0 u1 u2 g.d */
    __m256d V = q0 * _mm256_broadcast_sd(&o[0]) + q1 * _mm256_broadcast_sd(&o[1]) +
                q2 * _mm256_broadcast_sd(&o[2]) + q3;             /* v0 v1 v2 w */
    __m256d X = _mm256_unpacklo_pd(U, V), Y = _mm256_unpackhi_pd(U, V); /* u0 v0 u2 v2; u1 v1 . w */
    __m128d x2 = _mm256_extractf128_pd(X, 1), y2 = _mm256_extractf128_pd(Y, 1);
    __m128d ab = _mm256_castpd256_pd128(X) * _mm256_castpd256_pd128(d0) +
                 _mm256_castpd256_pd128(Y) * _mm256_castpd256_pd128(d1) +
                 x2 * _mm256_castpd256_pd128(d2);                 /* a, b */
    __m128d vo = _mm256_castpd256_pd128(V) * _mm_loadu_pd(o);     /* v0 o0, v1 o1 */
    double a = _mm_cvtsd_f64(ab), b = _mm_cvtsd_f64(_mm_unpackhi_pd(ab, ab));
    double c = _mm_cvtsd_f64(vo) + _mm_cvtsd_f64(_mm_unpackhi_pd(vo, vo)) +
               _mm_cvtsd_f64(_mm_unpackhi_pd(x2, x2)) * o[2] +
               _mm_cvtsd_f64(_mm_unpackhi_pd(y2, y2));
    return quadric_intervals_c(p, a, b, c, kr, out);
}
#endif

/* The quadric's intervals on the whole line o + t d (d from kr), at most 2: the fastest
 * form this machine has. */
static inline int quadric_spans(const CsgPrim *p, const double o[3], const KRay *kr,
                                CsgInterval out[2])
{
#if KERNEL_AVX
    if (kernel_avx())
        return quadric_spans_avx(p, o, kr, out);
#endif
    return quadric_spans_c(p, o, kr, out);
}

int prim_quadric_form(int form, const CsgPrim *p, const double o[3], const KRay *kr,
                      CsgInterval out[2])
{
    switch (form) {
#if KERNEL_AVX
    case 1: return kernel_avx() ? quadric_spans_avx(p, o, kr, out) : -1;
#endif
    case 0: return quadric_spans_c(p, o, kr, out);
    default: return -1;
    }
}

/* The quadric's intervals inside the planes' window [lo, hi]. */
static int clip_window(const CsgInterval q[2], int nq, CsgEnd lo, CsgEnd hi, CsgInterval out[2])
{
    int n = 0;
    for (int i = 0; i < nq; i++) {
        CsgEnd a = q[i].in.t > lo.t ? q[i].in : lo;
        CsgEnd b = q[i].out.t < hi.t ? q[i].out : hi;
        if (a.t < b.t) {
            out[n].in = a;
            out[n].out = b;
            n++;
        }
    }
    return n;
}

/* The planes' window of a PK_AXIS primitive on the line o + t d: [*lo, *hi] with the
 * surfaces (plane + 1, 0 for none) that give them; false when a plane parallel to the ray
 * leaves it outside.  The loop of every axis plane, in order: a later plane replaces an end
 * only when strictly tighter. */
static bool axis_window(const CsgPrim *p, const double o[3], const KRay *kr, double *lo,
                        double *hi, int *slo, int *shi)
{
    const double *d = kr->r.d, *inv = kr->inv;
    for (int k = 0; k < p->nplanes; k++) {
        int ax = p->pax[k];
        const double *h = p->plane[k];
        if (fabs(d[ax]) <= CSG_EPS_PARALLEL * kr->dlen) {
            if (h[ax] * o[ax] + h[3] > 0)
                return false;
            continue;
        }
        double t = (p->pc[k] - o[ax]) * inv[ax];
        if (h[ax] * d[ax] > 0) {
            if (t < *hi) {
                *hi = t;
                *shi = k + 1;
            }
        } else if (t > *lo) {
            *lo = t;
            *slo = k + 1;
        }
    }
    return true;
}

/* Could POV-Ray decide cylinder p's side otherwise on this ray than the world test's
 * discriminant disc = b^2 - a c (of a t^2 + 2 b t + c, the origin moved by shift along d
 * into p's box)?  Both are the same quantity up to a positive factor, each rounded: where
 * |disc| is larger than both roundings can reach (CSG_POV_CYL_BAND of its terms' size, the
 * constant term's measured from the unshifted origin, as POV-Ray computes it: qnorm
 * shift^2 |d|^2 plus PovCyl.w for the moved origin), the two signs agree.  Also where |a| is
 * so small that POV-Ray may take the ray as parallel (to a cylinder's axis, a cone's side). */
static inline bool pov_cyl_band(const CsgPrim *p, double a, double b, double disc,
                                double shift, const KRay *kr)
{
    double w = p->qnorm * (shift * shift) * kr->dd + p->pcyl->w;
    return fabs(disc) <= CSG_POV_CYL_BAND * (b * b + fabs(a) * w) ||
           fabs(a) <= p->pcyl->par * kr->dd;
}

/* Does the end at t of p's side, on the line o + t d, lie so near a cap's plane that
 * rounding decides whether POV-Ray takes it (its z within [0, 1])?  Also true for a line
 * parallel to the caps (t = 0 there: its distance to their planes is constant).  The
 * tolerance scales with the ray's distance from the solid (shift), as POV-Ray's own
 * rounding does. */
static inline bool pov_cyl_rim(const CsgPrim *p, const double o[3], double shift,
                               const KRay *kr, double t)
{
    double tol = CSG_POV_CYL_RIM * (fabs(shift) * kr->dlen + p->pcyl->ext);
    for (int k = 0; k < 2; k++) {
        const double *h = p->plane[k];
        if (fabs(dot4(h, o, 1.0) + t * dot4(h, kr->r.d, 0.0)) <= tol)
            return true;
    }
    return false;
}

/* POV-Ray's hits on cylinder or cone p (its cone object, Cone::Intersect), over the whole
 * line, as one interval: the ray taken into the canonical frame by the inverse
 * (MInvTransPoint, MInvTransDirection), its direction made unit there by the reciprocal of
 * its length.  A cylinder: where a = D_x^2 + D_y^2 is above EPSILON, the roots of
 * a t^2 + 2 b t + c (c = P_x^2 + P_y^2 - 1, d = b^2 - a c >= 0: a tangent, d = 0, is a
 * hit) whose point has z within [0, 1].  A cone: a = D_x^2 + D_y^2 - D_z^2, b and c alike;
 * |a| below EPSILON is a ray along the side, one root -c / 2b where |b| is above EPSILON;
 * otherwise the roots as for the cylinder; each kept where its z is within [dist, 1].
 * Then, where |D_z| is above EPSILON, the ends z = 1 (radius 1) and z = dist (radius 1 for
 * a cylinder, dist for a cone) where their point lies within the radius (PovCyl.sf: which
 * plane each is).  Each t is divided by the length.  The interval runs from the first hit to the last (one hit: an
 * interval of no length, shown as POV-Ray shows it), its ends on the side (surface 0) or
 * a cap (plane + 1), in world t.  The caps are tested on an open cylinder too, where POV-Ray has
 * none: there they are planes of no surface (CsgPrim.invisible), so the interval is the
 * solid qcsg's test gives and the hits shown are POV-Ray's.  Returns the count of
 * intervals, 0 or 1. */
static int pov_cyl_span(const CsgPrim *p, const KRay *kr, CsgInterval out[2])
{
    const double (*inv)[4] = p->pcyl->inv;
    const double *wo = kr->r.o, *wd = kr->r.d;
    double P[3], D[3];
    for (int i = 0; i < 3; i++) {
        P[i] = wo[0] * inv[0][i] + wo[1] * inv[1][i] + wo[2] * inv[2][i] + inv[3][i];
        D[i] = wd[0] * inv[0][i] + wd[1] * inv[1][i] + wd[2] * inv[2][i];
    }
    double len = sqrt(D[0] * D[0] + D[1] * D[1] + D[2] * D[2]), k = 1.0 / len;
    for (int i = 0; i < 3; i++)
        D[i] *= k;
    const PovCyl *pc = p->pcyl;
    double t[4], dist = pc->dist;
    int sf[4], n = 0;
    if (!pc->cone) {
        double a = D[0] * D[0] + D[1] * D[1];
        if (a > CSG_POV_EPSILON) {
            double b = P[0] * D[0] + P[1] * D[1];
            double c = P[0] * P[0] + P[1] * P[1] - 1.0;
            double d = b * b - a * c;
            if (d >= 0.0) {
                d = sqrt(d);
                double r[2] = {(-b + d) / a, (-b - d) / a};
                for (int i = 0; i < 2; i++) {
                    double z = P[2] + r[i] * D[2];
                    if (z >= 0.0 && z <= 1.0) {
                        t[n] = r[i] / len;
                        sf[n++] = 0;
                    }
                }
            }
        }
    } else {
        double a = D[0] * D[0] + D[1] * D[1] - D[2] * D[2];
        double b = D[0] * P[0] + D[1] * P[1] - D[2] * P[2];
        double c = P[0] * P[0] + P[1] * P[1] - P[2] * P[2];
        double r[2];
        int m = 0;
        if (fabs(a) < CSG_POV_EPSILON) {
            if (fabs(b) > CSG_POV_EPSILON)
                r[m++] = -0.5 * c / b;  /* along the side: one hit */
        } else {
            double d = b * b - a * c;
            if (d >= 0.0) {
                d = sqrt(d);
                r[m++] = (-b - d) / a;
                r[m++] = (-b + d) / a;
            }
        }
        for (int i = 0; i < m; i++) {
            double z = P[2] + r[i] * D[2];
            if (z >= dist && z <= 1.0) {
                t[n] = r[i] / len;
                sf[n++] = 0;
            }
        }
    }
    if (fabs(D[2]) > CSG_POV_EPSILON)
        for (int end = 0; end < 2; end++) {  /* z = 1, radius 1; z = dist, radius dist */
            double u = ((end ? dist : 1.0) - P[2]) / D[2];
            double x = P[0] + u * D[0], y = P[1] + u * D[1];
            if (x * x + y * y <= (end && pc->cone ? dist * dist : 1.0)) {
                t[n] = u / len;
                sf[n++] = pc->sf[end];
            }
        }
    if (n == 0)
        return 0;
    int f = 0, l = 0;
    for (int i = 1; i < n; i++) {
        f = t[i] < t[f] ? i : f;
        l = t[i] > t[l] ? i : l;
    }
    out[0].in = end_at(t[f], p, sf[f]);
    out[0].out = end_at(t[l], p, sf[l]);
    return 1;
}

/* pov_cyl_span on the line moved by shift along d (spans_local's frame: rebased_spans adds
 * the shift back). */
static int pov_cyl_local(const CsgPrim *p, const KRay *kr, double shift, CsgInterval out[2])
{
    if (!pov_cyl_span(p, kr, out))
        return 0;
    out[0].in.t -= shift;
    out[0].out.t -= shift;
    return 1;
}

/* PK_AXIS: a quadric with no cross terms (its axes are the world's) clipped by planes
 * normal to world axes: a cylinder, cone, paraboloid or hyperboloid standing along an axis,
 * as OpenSCAD scripts mostly place them.  A third of the general form's products, and the
 * planes cut by the ray's inverse direction instead of a division each.  The camera's
 * hottest test, so ends are kept as (t, surface) pairs and made CsgEnds only on output
 * (prim NULL at an infinite end, as end_at): the same intervals as clipping
 * quadric_intervals_c to the planes' window, with no CsgEnd copied on the way.
 *
 * o is the ray's origin, moved by shift along d when `shifted` (rebased_spans): every end
 * is found from o and written out as t + shift, its primitive still chosen by the unshifted
 * t (a constant argument: each caller gets its own copy, and the unshifted one adds nothing,
 * which keeps a -0 end -0).  Two caps on one axis, facing apart (CsgPrim.slab: a capped
 * cylinder or cone), are the window without the loop: the cap the ray leaves through is the
 * one whose outward normal points along d, and each is compared with its own infinity, as
 * the loop does when the two fall on different sides. */
KERNEL_INLINE int axis_core(const CsgPrim *p, const double o[3], const KRay *kr, double shift,
                            bool shifted, CsgInterval out[2])
{
    if (p->pov_obb && kr->axial && !prim_pov_object_bbox(p->pcyl->obb, kr))
        return 0;
    const double *d = kr->r.d;
    double lo = -CSG_INF, hi = CSG_INF;
    int slo = 0, shi = 0;
    int ax = p->pax[0];
    double x = p->slab ? p->plane[0][ax] * d[ax] : 0.0;
    if (p->slab && fabs(d[ax]) > CSG_EPS_PARALLEL * kr->dlen && (x > 0 || x < 0)) {
        double ta = (p->pc[0] - o[ax]) * kr->inv[ax], tb = (p->pc[1] - o[ax]) * kr->inv[ax];
        double tx = x > 0 ? ta : tb, tn = x > 0 ? tb : ta;  /* exit, entry */
        if (tx < hi) {
            hi = tx;
            shi = x > 0 ? 1 : 2;
        }
        if (tn > lo) {
            lo = tn;
            slo = x > 0 ? 2 : 1;
        }
    } else if (!axis_window(p, o, kr, &lo, &hi, &slo, &shi)) {
        return p->pcyl && pov_cyl_rim(p, o, shift, kr, 0.0) ? pov_cyl_span(p, kr, out) : 0;
    }
    if (!(lo < hi))
        return p->pcyl && pov_cyl_rim(p, o, shift, kr, 0.0) ? pov_cyl_span(p, kr, out) : 0;
    double A = p->Q[0][0], B = p->Q[1][1], C = p->Q[2][2];
    double G = p->Q[0][3], H = p->Q[1][3], I = p->Q[2][3];
    double a = A * d[0] * d[0] + B * d[1] * d[1] + C * d[2] * d[2];
    double b = (A * o[0] + G) * d[0] + (B * o[1] + H) * d[1] + (C * o[2] + I) * d[2];
    double c = (A * o[0] + 2 * G) * o[0] + (B * o[1] + 2 * H) * o[1] +
               (C * o[2] + 2 * I) * o[2] + p->Q[3][3];
    if (p->pcyl && pov_cyl_band(p, a, b, b * b - a * c, shift, kr))
        return pov_cyl_span(p, kr, out);
    double q[4];
    int nq = quadric_ends(p, a, b, c, kr, q);
    if (p->pcyl)
        for (int i = 0; i < 2 * nq; i++)
            if (fabs(q[i]) < CSG_INF && pov_cyl_rim(p, o, shift, kr, q[i]))
                return pov_cyl_span(p, kr, out);
    /* clipped to [lo, hi]: an end from the window where it is the tighter one */
    int m = 0;
    for (int i = 0; i < nq; i++) {
        bool qin = q[2 * i] > lo, qout = q[2 * i + 1] < hi;
        double a0 = qin ? q[2 * i] : lo, b0 = qout ? q[2 * i + 1] : hi;
        if (a0 < b0) {
            out[m].in = end_at(a0, p, qin ? 0 : slo);
            out[m].out = end_at(b0, p, qout ? 0 : shi);
            if (shifted) {
                out[m].in.t = a0 + shift;
                out[m].out.t = b0 + shift;
            }
            m++;
        }
    }
    return m;
}

static int axis_spans(const CsgPrim *p, const double o[3], const KRay *kr, CsgInterval out[2])
{
    return axis_core(p, o, kr, 0.0, false, out);
}

/* A bounded PK_AXIS primitive whose box the ray crosses over [t0, t1]: re-based at the
 * middle of the crossing, as rebased_spans does. */
static int axis_rebased(const CsgPrim *p, const KRay *r, double t0, double t1,
                        CsgInterval out[2])
{
    double shift = (t0 + t1) / 2;
    double o[3];
    for (int i = 0; i < 3; i++)
        o[i] = r->r.o[i] + shift * r->r.d[i];
    return axis_core(p, o, r, shift, true, out);
}

/* The clipped quadric's intervals on the line o + t d: the planes cut the line to one
 * window [lo, hi], inside which the quadric's intervals lie. */
static int spans_local(const CsgPrim *p, const double o[3], double shift, const KRay *kr,
                       CsgInterval out[2])
{
    if (p->nplanes == 0)
        return quadric_spans(p, o, kr, out);  /* a bare quadric: no window to clip to */
    if (p->pov_obb && kr->axial && !prim_pov_object_bbox(p->pcyl->obb, kr))
        return 0;
    const double *d = kr->r.d;
    CsgEnd lo = end_at(-CSG_INF, p, 0), hi = end_at(CSG_INF, p, 0);
    for (int k = 0; k < p->nplanes; k++) {
        const double *h = p->plane[k];
        double nd = dot4(h, d, 0.0), no = dot4(h, o, 1.0);
        if (fabs(nd) <= CSG_EPS_PARALLEL * kr->dlen) {  /* |n| = 1 */
            if (no > 0)
                return p->pcyl && pov_cyl_rim(p, o, shift, kr, 0.0) ? pov_cyl_local(p, kr, shift, out)
                                                                   : 0;
            continue;
        }
        double t = -no / nd;
        if (nd > 0 && t < hi.t)
            hi = end_at(t, p, k + 1);
        else if (nd < 0 && t > lo.t)
            lo = end_at(t, p, k + 1);
    }
    if (!(lo.t < hi.t))
        return 0;
    if (!p->has_quadric) {
        out[0].in = lo;
        out[0].out = hi;
        return 1;
    }
    CsgInterval q[2];
    if (p->pcyl) {  /* a cylinder: rays near its tangent, rim or axis as POV-Ray's */
        double a, b, c;
        quadric_abc_c(p, o, kr, &a, &b, &c);
        int nq = pov_cyl_band(p, a, b, b * b - a * c, shift, kr)
                     ? -1 : quadric_intervals_c(p, a, b, c, kr, q);
        for (int i = 0; i < nq; i++)
            if ((fabs(q[i].in.t) < CSG_INF && pov_cyl_rim(p, o, shift, kr, q[i].in.t)) ||
                (fabs(q[i].out.t) < CSG_INF && pov_cyl_rim(p, o, shift, kr, q[i].out.t)))
                nq = -1;
        return nq >= 0 ? clip_window(q, nq, lo, hi, out) : pov_cyl_local(p, kr, shift, out);
    }
    int nq = quadric_spans(p, o, kr, q);
    return clip_window(q, nq, lo, hi, out);
}

static int sphere_spans(const CsgPrim *p, const KRay *kr, CsgInterval out[2])
{
    double t0, t1;
    if (!sphere_roots(p->center, p->r2, kr, &t0, &t1))
        return 0;
    out[0].in = (CsgEnd){t0, p, 0, 0, 0};
    out[0].out = (CsgEnd){t1, p, 0, 0, 0};
    return 1;
}

/* One axis of POV-Ray's bounding-tree test (its leaf's Check_And_Enqueue): the origin and
 * 1 / d as floats, the near-or-far time (lo - o) / d in float, the other one that plus
 * size / d, added in double. */
static void pov_slab(float lo, float size, float o, float den, bool pos, double *tn,
                     double *tf)
{
    double a = (double)((lo - o) * den), b = a + (double)(size * den);
    *tn = pos ? a : b;
    *tf = pos ? b : a;
}

/* POV-Ray 3.7's bounding tree's test of a top-level object's leaf before the object, as a
 * box meets it (Check_And_Enqueue): x first, then y and z each narrowing [dmin, dmax] and
 * leaving as soon as it is empty or behind the ray (EPSILON 1e-10; an axis the ray runs
 * across, d = 0, only checks the origin's slab).  It misses some rays through the box's
 * edges that the box itself hits.  (The object's own single-precision test after it,
 * Intersect_BBox, is none for a box: POV-Ray's Box overrides it to pass every ray.) */
static bool pov_bbox_hit(const float bb[6], const KRay *kr)
{
    const float *lo = bb, *size = bb + 3;
    double dmin = -2e10, dmax = 2e10;  /* BOUND_HUGE */
    for (int i = 0; i < 3; i++) {
        float o = round_float(kr->r.o[i]);
        double d = kr->r.d[i];
        if (d == 0) {
            if (o < lo[i] || o > size[i] + lo[i])
                return false;
            continue;
        }
        double tn, tf;
        pov_slab(lo[i], size[i], o, round_float(kr->inv[i]), d > 0, &tn, &tf);
        if (i == 0) {
            if (tf < 1e-10 || tn > tf)
                return false;
            dmin = tn;
            dmax = tf;
        } else if (tf < dmax) {
            if (tf < 1e-10 || (tn > dmin ? tn > tf : dmin > tf))
                return false;
            dmin = tn > dmin ? tn : dmin;
            dmax = tf;
        } else if (tn > dmin) {
            if (tn > dmax)
                return false;
            dmin = tn;
        }
    }
    return true;
}

/* The slab test of the box [lo, hi] along o + t d as POV-Ray 3.7 makes it, so that rays
 * through an edge or a corner agree with it: the times are divisions, the axes are taken
 * x, y, z, and where a later axis's time lies within CSG_EPS_BOX_EDGE of the one so far it
 * does not move it, but takes the face over if the ray runs more along its axis than along
 * the face's.  neg[i]: d[i] < 0; an axis in `skip` is one the ray runs along (its origin is
 * known inside that slab) and bounds nothing.  False for a miss, else the entry and exit
 * times and their axes. */
static inline bool box_slabs(const double lo[3], const double hi[3], const double o[3],
                             const double d[3], const bool neg[3], unsigned skip, double *tn,
                             double *tf, int *an, int *af)
{
    double n = -CSG_INF, f = CSG_INF;
    int sn = -1, sf = -1;  /* the axes of the faces so far */
    for (int i = 0; i < 3; i++) {
        if (skip >> i & 1)
            continue;
        double a = ((neg[i] ? hi : lo)[i] - o[i]) / d[i];
        double b = ((neg[i] ? lo : hi)[i] - o[i]) / d[i];
        double along = fabs(d[i]);
        if (sn >= 0 && b < n)
            return false;  /* POV-Ray: an exit before the entry so far is a miss */
        if (sf < 0 || b <= f - CSG_EPS_BOX_EDGE) {
            f = b;
            sf = i;
        } else if (b <= f + CSG_EPS_BOX_EDGE && along > fabs(d[sf])) {
            sf = i;
        }
        if (sn < 0 || a >= n + CSG_EPS_BOX_EDGE) {
            n = a;
            sn = i;
        } else if (a >= n - CSG_EPS_BOX_EDGE && along > fabs(d[sn])) {
            sn = i;
        }
    }
    *tn = n;
    *tf = f;
    *an = sn;
    *af = sf;
    return sf >= 0 && n <= f;
}

/* A box's interval from box_slabs' answer: surfaces from face[][] by the sides the ray
 * meets.  A ray that only touches an edge (entry time = exit time) hits it, as in POV-Ray,
 * on the face it leaves by, or under an odd number of differences and intersections on
 * the one it enters by (CsgPrim.touch_in). */
static inline int box_interval(const CsgPrim *p, const bool neg[3], double tn, double tf,
                               int an, int af, CsgInterval out[2])
{
    int sf = neg[af] ? p->face[af][0] : p->face[af][1];
    int sn = tn == tf && !p->touch_in ? sf : neg[an] ? p->face[an][1] : p->face[an][0];
    out[0].in = (CsgEnd){tn, p, (uint8_t)sn, 0, 0};
    out[0].out = (CsgEnd){tf, p, (uint8_t)sf, 0, 0};
    return 1;
}

/* An axis-aligned box: box_slabs in world space.  A ray with a zero direction component
 * takes the general path, which handles it. */
static int box_spans(const CsgPrim *p, const KRay *kr, CsgInterval out[2])
{
    if (p->pov_bb && !pov_bbox_hit(p->pbb, kr))
        return 0;
    if (kr->axial)
        return spans_local(p, kr->r.o, 0.0, kr, out);
    double tn, tf;
    int an, af;
    if (!box_slabs(p->box.lo, p->box.hi, kr->r.o, kr->r.d, kr->neg, 0, &tn, &tf, &an, &af))
        return 0;
    return box_interval(p, kr->neg, tn, tf, an, af, out);
}

/* A box under a matrix (PK_TBOX), as POV-Ray's box meets a ray: the origin and direction
 * taken into the box's frame by POV-Ray's inverse (MInvTransPoint, MInvTransDirection: x,
 * y, z, then the translation, summed in that order), then box_slabs there.  A direction
 * component within POV-Ray's EPSILON of 0 runs along its slab: the ray misses unless its
 * origin lies in it.  The times are the world ray's (the map is affine). */
static int tbox_spans(const CsgPrim *p, const KRay *kr, CsgInterval out[2])
{
    if (p->pov_bb && !pov_bbox_hit(p->pbb, kr))
        return 0;
    const PovBox *b = p->pbox;
    const double *wo = kr->r.o, *wd = kr->r.d;
    double o[3], d[3];
    bool neg[3];
    unsigned skip = 0;
    for (int i = 0; i < 3; i++) {
        o[i] = wo[0] * b->inv[0][i] + wo[1] * b->inv[1][i] + wo[2] * b->inv[2][i] + b->inv[3][i];
        d[i] = wd[0] * b->inv[0][i] + wd[1] * b->inv[1][i] + wd[2] * b->inv[2][i];
        neg[i] = d[i] < 0;
        if (fabs(d[i]) <= CSG_POV_EPSILON) {
            if (o[i] < b->lo[i] || o[i] > b->hi[i])
                return 0;
            skip |= 1u << i;
        }
    }
    double tn, tf;
    int an, af;
    if (!box_slabs(b->lo, b->hi, o, d, neg, skip, &tn, &tf, &an, &af))
        return 0;
    return box_interval(p, neg, tn, tf, an, af, out);
}

/* For a bounded primitive the ray is first moved to the middle of its crossing of the box:
 * the quadric's constant term is then of the order of the solid's size, not of the squared
 * distance to it, so a solid 1e6 units away loses nothing to cancellation. */
static int rebased_spans(const CsgPrim *p, const KRay *r, double t0, double t1,
                         CsgInterval out[2])
{
    if (p->kind == PK_AXIS)
        return axis_rebased(p, r, t0, t1, out);
    double shift = (t0 + t1) / 2;
    double o[3];
    for (int i = 0; i < 3; i++)
        o[i] = r->r.o[i] + shift * r->r.d[i];
    int n = spans_local(p, o, shift, r, out);
    for (int i = 0; i < n; i++) {
        out[i].in.t += shift;
        out[i].out.t += shift;
    }
    return n;
}

/* A flat dispatch of tail calls (no stack frame of its own), the bare unbounded quadric
 * first: the general form's commonest use and the benchmark's. */
int prim_spans(const CsgPrim *p, const KRay *r, double t0, double t1, CsgInterval out[2])
{
    if (p->kind == PK_GENERIC && p->nplanes == 0 && !p->bounded)
        return quadric_spans(p, r->r.o, r, out);
    if (p->kind == PK_SPHERE)
        return sphere_spans(p, r, out);
    if (p->kind == PK_BOX)
        return box_spans(p, r, out);
    if (p->kind == PK_TBOX)
        return tbox_spans(p, r, out);
    if (p->bounded)
        return rebased_spans(p, r, t0, t1, out);
    return p->kind == PK_AXIS ? axis_spans(p, r->r.o, r, out) : spans_local(p, r->r.o, 0.0, r, out);
}

/* box_hit on p->bb (bb_hit: the faces picked by the ray's near and far indices). */
static inline bool axis_box_hit(const CsgPrim *p, const KRay *r, double *t0, double *t1)
{
    return r->axial ? box_hit_axial(&p->box, r, t0, t1) : bb_hit(p->bb, r, t0, t1);
}

int prim_axis_query(const CsgPrim *p, const KRay *r, CsgStats *st, CsgInterval out[2])
{
    double t0, t1;
    st->box_tests++;
    if (!axis_box_hit(p, r, &t0, &t1))
        return 0;
    st->prim_tests++;
    return axis_rebased(p, r, t0, t1, out);
}

int prim_query(const CsgPrim *p, const KRay *r, CsgStats *st, CsgInterval out[2])
{
    if (p->kind == PK_SPHERE || p->kind == PK_BOX || p->kind == PK_TBOX) {
        st->prim_tests++;
        return p->kind == PK_SPHERE ? sphere_spans(p, r, out)
               : p->kind == PK_BOX  ? box_spans(p, r, out)
                                    : tbox_spans(p, r, out);
    }
    if (p->kind == PK_AXIS && p->bounded)
        return prim_axis_query(p, r, st, out);
    double t0 = 0, t1 = 0;
    if (p->bounded) {
        st->box_tests++;
        if (!box_hit(&p->box, r, &t0, &t1))
            return 0;
    }
    st->prim_tests++;
    return prim_spans(p, r, t0, t1, out);
}

#if KERNEL_AVX
/* The lanes of v where mask m (from a compare) is set, as bits. */
#define LANES(m) ((unsigned)_mm256_movemask_pd(m))

/* prim_query for the rays `lanes` of kr (bits; one octant, no zero direction component;
 * R their numbers in lanes): n[i] intervals of ray i into out[i], the counters as four
 * calls of prim_query would count them.  Spheres and bounded PK_AXIS primitives cut by one
 * slab (capped cylinders, cones and frusta) are tested in four lanes, each lane the scalar
 * test's IEEE operations in its order, so the same ends: sphere_roots, and bb_hit,
 * axis_rebased and axis_core's common path (the slab not parallel to the ray, a clearly
 * positive leading coefficient).  A lane off that path takes axis_rebased from the same
 * box crossing.  Returns false, having done nothing, for other kinds. */
__attribute__((target("avx"))) bool prim_query4(const CsgPrim *p, const KRay kr[4],
                                                const KRay4 *R, unsigned lanes, CsgStats *st,
                                                CsgInterval *const out[4], int n[4])
{
    unsigned cnt = (unsigned)__builtin_popcount(lanes);
    if (p->kind == PK_SPHERE) {
        st->prim_tests += cnt;
        double t0[4], t1[4];
        unsigned hit = sphere_roots4(p->center, p->r2, R, t0, t1);
        for (int i = 0; i < 4; i++) {
            if (!(lanes >> i & 1))
                continue;
            n[i] = hit >> i & 1;
            out[i][0].in = (CsgEnd){t0[i], p, 0, 0, 0};
            out[i][0].out = (CsgEnd){t1[i], p, 0, 0, 0};
        }
        return true;
    }
    if (p->kind != PK_AXIS || !p->bounded || !p->slab)
        return false;  /* (the lanes' rays are not axial: no pov_obb test) */
    st->box_tests += cnt;
    /* bb_hit: the same faces (the rays share an octant) and the same max and min order */
    __m256d bn[3], bf[3];
    for (int a = 0; a < 3; a++) {
        bn[a] = (_mm256_set1_pd(p->bb[kr[0].near[a]]) - R->o[a]) * R->inv[a];
        bf[a] = (_mm256_set1_pd(p->bb[kr[0].far[a]]) - R->o[a]) * R->inv[a];
    }
    __m256d blo = _mm256_max_pd(bn[2], _mm256_max_pd(bn[0], bn[1]));
    __m256d bhi = _mm256_min_pd(bf[2], _mm256_min_pd(bf[0], bf[1]));
    unsigned in_box = LANES(_mm256_cmp_pd(blo, bhi, _CMP_LE_OQ)) & lanes;
    for (int i = 0; i < 4; i++)
        if (lanes >> i & 1)
            n[i] = 0;
    if (!in_box)
        return true;
    st->prim_tests += (unsigned)__builtin_popcount(in_box);
    /* axis_rebased: the origin moved to the middle of the box crossing */
    __m256d shift = (blo + bhi) / _mm256_set1_pd(2.0), o[3];
    for (int a = 0; a < 3; a++)
        o[a] = R->o[a] + shift * R->d[a];
    /* axis_core's slab: the cap the ray leaves through faces along d */
    int ax = p->pax[0];
    __m256d x = _mm256_set1_pd(p->plane[0][ax]) * R->d[ax], zero = _mm256_setzero_pd();
    __m256d absd = _mm256_andnot_pd(_mm256_set1_pd(-0.0), R->d[ax]);
    unsigned ok = LANES(_mm256_cmp_pd(absd, _mm256_set1_pd(CSG_EPS_PARALLEL) * R->dlen,
                                      _CMP_GT_OQ)) &
                  LANES(_mm256_cmp_pd(x, zero, _CMP_NEQ_OQ));
    __m256d pos = _mm256_cmp_pd(x, zero, _CMP_GT_OQ);
    __m256d ta = (_mm256_set1_pd(p->pc[0]) - o[ax]) * R->inv[ax];
    __m256d tb = (_mm256_set1_pd(p->pc[1]) - o[ax]) * R->inv[ax];
    __m256d tx = _mm256_blendv_pd(tb, ta, pos), tn = _mm256_blendv_pd(ta, tb, pos);
    __m256d inf = _mm256_set1_pd(CSG_INF);
    __m256d txin = _mm256_cmp_pd(tx, inf, _CMP_LT_OQ), tnin = _mm256_cmp_pd(tn, -inf, _CMP_GT_OQ);
    __m256d hi = _mm256_blendv_pd(inf, tx, txin), lo = _mm256_blendv_pd(-inf, tn, tnin);
    /* the window's surfaces: 1 or 2 for the caps, 0 where an end stayed infinite */
    __m256d shi = _mm256_blendv_pd(zero, _mm256_blendv_pd(_mm256_set1_pd(2), _mm256_set1_pd(1), pos),
                                   txin);
    __m256d slo = _mm256_blendv_pd(zero, _mm256_blendv_pd(_mm256_set1_pd(1), _mm256_set1_pd(2), pos),
                                   tnin);
    unsigned open = LANES(_mm256_cmp_pd(lo, hi, _CMP_LT_OQ));
    /* a, b and c of the diagonal quadric, as axis_core sums them */
    const double(*Q)[4] = p->Q;
    __m256d A = _mm256_set1_pd(Q[0][0]), B = _mm256_set1_pd(Q[1][1]), C = _mm256_set1_pd(Q[2][2]);
    __m256d G = _mm256_set1_pd(Q[0][3]), H = _mm256_set1_pd(Q[1][3]), I = _mm256_set1_pd(Q[2][3]);
    __m256d G2 = _mm256_set1_pd(2 * Q[0][3]), H2 = _mm256_set1_pd(2 * Q[1][3]);
    __m256d I2 = _mm256_set1_pd(2 * Q[2][3]);
    const __m256d *d = R->d;
    __m256d qa = A * d[0] * d[0] + B * d[1] * d[1] + C * d[2] * d[2];
    __m256d qb = (A * o[0] + G) * d[0] + (B * o[1] + H) * d[1] + (C * o[2] + I) * d[2];
    __m256d qc = (A * o[0] + G2) * o[0] + (B * o[1] + H2) * o[1] + (C * o[2] + I2) * o[2] +
                 _mm256_set1_pd(Q[3][3]);
    /* quadric_ends with a clearly positive: the stable roots, one interval on a hit */
    ok &= LANES(_mm256_cmp_pd(qa, _mm256_set1_pd(p->lin_eps) * R->dd, _CMP_GT_OQ));
    __m256d disc = qb * qb - qa * qc;
    if (p->pcyl) {  /* pov_cyl_band's rays take the scalar test, which decides them */
        __m256d w = _mm256_set1_pd(p->qnorm) * (shift * shift) * R->dd + _mm256_set1_pd(p->pcyl->w);
        __m256d absdisc = _mm256_andnot_pd(_mm256_set1_pd(-0.0), disc);
        __m256d band = _mm256_or_pd(
            _mm256_cmp_pd(absdisc, _mm256_set1_pd(CSG_POV_CYL_BAND) * (qb * qb + qa * w),
                          _CMP_LE_OQ),
            _mm256_cmp_pd(qa, _mm256_set1_pd(p->pcyl->par) * R->dd, _CMP_LE_OQ));
        ok &= ~LANES(band);
    }
    __m256d sq = _mm256_sqrt_pd(disc);
    __m256d sgn = _mm256_and_pd(qb, _mm256_set1_pd(-0.0));
    __m256d q = -(qb + _mm256_or_pd(sq, sgn));  /* copysign(sqrt(disc), b) */
    __m256d r0 = q / qa, r1 = qc / q;
    __m256d lt = _mm256_cmp_pd(r0, r1, _CMP_LT_OQ);
    __m256d t0 = _mm256_blendv_pd(r1, r0, lt), t1 = _mm256_blendv_pd(r0, r1, lt);
    unsigned root = LANES(_mm256_cmp_pd(disc, zero, _CMP_GE_OQ)) &
                    LANES(_mm256_cmp_pd(q, zero, _CMP_NEQ_OQ)) &
                    LANES(_mm256_cmp_pd(t0, t1, _CMP_LT_OQ));
    if (p->pcyl) {  /* pov_cyl_rim's rays (a side end at a cap's plane) take the scalar test:
                       a root within twice its tolerance, over |d_ax|, of a cap's time */
        __m256d sign = _mm256_set1_pd(-0.0);
        __m256d tol = _mm256_set1_pd(2 * CSG_POV_CYL_RIM) *
                      (_mm256_andnot_pd(sign, shift) * R->dlen + _mm256_set1_pd(p->pcyl->ext)) *
                      _mm256_andnot_pd(sign, R->inv[ax]);
        __m256d m = _mm256_min_pd(_mm256_min_pd(_mm256_andnot_pd(sign, t0 - ta),
                                                _mm256_andnot_pd(sign, t0 - tb)),
                                  _mm256_min_pd(_mm256_andnot_pd(sign, t1 - ta),
                                                _mm256_andnot_pd(sign, t1 - tb)));
        ok &= ~(LANES(_mm256_cmp_pd(m, tol, _CMP_LE_OQ)) & root);
    }
    /* clipped to the window */
    __m256d qin = _mm256_cmp_pd(t0, lo, _CMP_GT_OQ), qout = _mm256_cmp_pd(t1, hi, _CMP_LT_OQ);
    __m256d a0 = _mm256_blendv_pd(lo, t0, qin), b0 = _mm256_blendv_pd(hi, t1, qout);
    unsigned keep = LANES(_mm256_cmp_pd(a0, b0, _CMP_LT_OQ));
    __m256d sin_ = _mm256_blendv_pd(slo, zero, qin), sout = _mm256_blendv_pd(shi, zero, qout);
    double ia[4], ib[4], ea[4], eb[4], si[4], so[4];
    _mm256_storeu_pd(ia, a0 + shift);
    _mm256_storeu_pd(ib, b0 + shift);
    _mm256_storeu_pd(ea, a0);
    _mm256_storeu_pd(eb, b0);
    _mm256_storeu_pd(si, sin_);
    _mm256_storeu_pd(so, sout);
    double lo4[4], hi4[4];
    _mm256_storeu_pd(lo4, blo);
    _mm256_storeu_pd(hi4, bhi);
    for (int i = 0; i < 4; i++) {
        if (!(in_box >> i & 1))
            continue;
        if (!(ok >> i & 1)) {  /* off the common path: the scalar test, same crossing */
            n[i] = axis_rebased(p, &kr[i], lo4[i], hi4[i], out[i]);
            continue;
        }
        if (!(open >> i & 1) || !(root >> i & 1) || !(keep >> i & 1))
            continue;
        out[i][0].in = end_at(ea[i], p, (int)si[i]);
        out[i][0].out = end_at(eb[i], p, (int)so[i]);
        out[i][0].in.t = ia[i];
        out[i][0].out.t = ib[i];
        n[i] = 1;
    }
    return true;
}
#endif

bool prim_inside(const CsgPrim *p, const double x[3])
{
    if (p->kind == PK_SPHERE) {
        double v[3] = {x[0] - p->center[0], x[1] - p->center[1], x[2] - p->center[2]};
        return v[0] * v[0] + v[1] * v[1] + v[2] * v[2] <= p->r2;
    }
    for (int k = 0; k < p->nplanes; k++)
        if (dot4(p->plane[k], x, 1.0) > 0)
            return false;
    if (!p->has_quadric)
        return true;
    double f = 0;
    double v[4] = {x[0], x[1], x[2], 1.0};
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            f += v[i] * p->Q[i][j] * v[j];
    return f <= 0;
}

void csg_end_normal(const CsgEnd *e, const double x[3], double n[3])
{
    const CsgPrim *p = e->prim;
    if (!p) {
        n[0] = n[1] = 0;
        n[2] = 1;
        return;
    }
    if (p->mesh) {
        mesh_end_normal(e, x, n);
        return;
    }
    if (e->surface == 0 && p->pcyl) {
        /* as POV-Ray's Cone::Normal: the point into the canonical frame (MInvTransPoint),
         * its z dropped (a cylinder) or negated (a cone), out again as a normal
         * (MTransNormal) */
        const double (*inv)[4] = p->pcyl->inv;
        double P[3];
        for (int i = 0; i < 3; i++)
            P[i] = x[0] * inv[0][i] + x[1] * inv[1][i] + x[2] * inv[2][i] + inv[3][i];
        P[2] = p->pcyl->cone ? -P[2] : 0.0;  /* a cone's z negated */
        for (int i = 0; i < 3; i++)
            n[i] = P[0] * inv[i][0] + P[1] * inv[i][1] + P[2] * inv[i][2];
    } else if (e->surface == 0) {
        for (int i = 0; i < 3; i++)
            n[i] = p->Q[i][0] * x[0] + p->Q[i][1] * x[1] + p->Q[i][2] * x[2] + p->Q[i][3];
    } else if (p->pcyl) {
        for (int i = 0; i < 3; i++)
            n[i] = p->pcyl->cap[e->surface - 1][i];
    } else if (p->pbox) {
        for (int i = 0; i < 3; i++)
            n[i] = p->pbox->normal[e->surface - 1][i];
    } else {
        for (int i = 0; i < 3; i++)
            n[i] = p->plane[e->surface - 1][i];
    }
    double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double s = (e->flip ? -1.0 : 1.0) / (len > 0 ? len : 1.0);
    for (int i = 0; i < 3; i++)
        n[i] *= s;
}
