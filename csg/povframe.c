/* povframe.c - primitives as POV-Ray 3.7.0.10 holds them, where rounding decides a ray:
 * the frames, inverses and single-precision bounding boxes it builds for boxes, cylinders
 * and cones (from the export's text, composed as it composes them), for the tests in prim.c
 * and worldray.c that copy its arithmetic.  Facts from POV-Ray's source, no code of it. */
#include "kernel.h"

#include <math.h>
#include <string.h>

/* POV-Ray's bounding box of a box at its top level, as it keeps it: the lower corner and the
 * size, each rounded to a float. */
void prim_mark_pov_bbox(CsgPrim *p)
{
    if (p->kind == PK_TBOX) {  /* its pbb is prim_pov_box's */
        p->pov_bb = true;
        return;
    }
    if (p->kind != PK_BOX)
        return;
    p->pov_bb = true;
    for (int i = 0; i < 3; i++) {
        p->pbb[i] = round_float(p->box.lo[i]);
        p->pbb[3 + i] = round_float(p->box.hi[i] - p->box.lo[i]);
    }
}

/* Recompute_BBox: the box ll + len (single precision) through the matrix M (MTransPoint),
 * its eight corners' extent clipped to half of BOUND_HUGE, in single precision again, into
 * out (lower corner, lengths). */
static void pov_recompute_bbox(const float ll[3], const float len[3], double M[4][4],
                               float out[6])
{
    double lo[3] = {2e10, 2e10, 2e10}, hi[3] = {-2e10, -2e10, -2e10};  /* BOUND_HUGE */
    for (int c = 0; c < 8; c++) {
        double x[3];
        for (int i = 0; i < 3; i++)
            x[i] = (double)ll[i] + (c >> i & 1 ? (double)len[i] : 0.0);
        for (int i = 0; i < 3; i++) {
            double w = x[0] * M[0][i] + x[1] * M[1][i] + x[2] * M[2][i] + M[3][i];
            lo[i] = w < lo[i] ? w : lo[i];
            hi[i] = w > hi[i] ? w : hi[i];
        }
    }
    for (int i = 0; i < 3; i++) {
        lo[i] = lo[i] < -1e10 ? -1e10 : lo[i];
        hi[i] = hi[i] > 1e10 ? 1e10 : hi[i];
        out[i] = round_float(lo[i]);
        out[3 + i] = round_float(hi[i] - lo[i]);
    }
}

/* POV-Ray's inverse of a 4x4 matrix m (MInvers; m is not changed): each entry a signed
 * cofactor over the determinant expanded along the first row.  The cofactor of (i, j), with
 * the rows a < b < c and the columns p < q < s that are left, is summed as POV-Ray sums it:
 * a_p b_q c_s + a_q b_s c_p + a_s b_p c_q - c_p b_q a_s - c_q b_s a_p - c_s b_p a_q. */
static void pov_inverse(double m[4][4], double r[4][4])
{
    double d[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            int rw[3], cl[3], nr = 0, nc = 0;
            for (int k = 0; k < 4; k++) {
                if (k != i)
                    rw[nr++] = k;
                if (k != j)
                    cl[nc++] = k;
            }
            const double *a = m[rw[0]], *b = m[rw[1]], *c = m[rw[2]];
            int P = cl[0], Q = cl[1], S = cl[2];
            d[i][j] = a[P] * b[Q] * c[S] + a[Q] * b[S] * c[P] + a[S] * b[P] * c[Q] -
                      c[P] * b[Q] * a[S] - c[Q] * b[S] * a[P] - c[S] * b[P] * a[Q];
        }
    double D = m[0][0] * d[0][0] - m[0][1] * d[0][1] + m[0][2] * d[0][2] - m[0][3] * d[0][3];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            r[i][j] = ((i + j) % 2 ? -d[j][i] : d[j][i]) / D;
}

void prim_pov_box(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, PovBox *b)
{
    /* the matrix as the export writes it and POV-Ray reads it: row i the image of axis i,
     * row 3 the translation */
    double M[4][4];
    for (int i = 0; i < 4; i++) {
        for (int j = 0; j < 3; j++)
            M[i][j] = m->m[j][i];
        M[i][3] = i == 3 ? 1.0 : 0.0;
    }
    pov_inverse(M, b->inv);
    const double *s = n->u.cube.size;
    for (int i = 0; i < 3; i++) {  /* local_cube's corners, the export's */
        b->lo[i] = n->u.cube.center ? -s[i] / 2 : 0.0;
        b->hi[i] = b->lo[i] + s[i];
    }
    /* local_cube's planes: 2i the lo face of axis i (normal -e_i), 2i + 1 the hi face.  Each
     * normal as POV-Ray's MTransNormal takes it: row j of the inverse against it. */
    for (int k = 0; k < 6; k++) {
        double v[3] = {0.0, 0.0, 0.0};
        v[k / 2] = k % 2 ? 1.0 : -1.0;
        for (int j = 0; j < 3; j++)
            b->normal[k][j] = v[0] * b->inv[j][0] + v[1] * b->inv[j][1] + v[2] * b->inv[j][2];
    }
    for (int i = 0; i < 3; i++) {
        p->face[i][0] = (uint8_t)(2 * i + 1);
        p->face[i][1] = (uint8_t)(2 * i + 2);
    }
    /* its bounds as POV-Ray keeps them (Compute_BBox, Recompute_BBox): the local box in
     * floats, its eight corners from those through the matrix (MTransPoint), their extent
     * clipped to half of BOUND_HUGE, then in floats again */
    float ll[3], sz[3];
    for (int i = 0; i < 3; i++) {
        ll[i] = round_float(b->lo[i]);
        sz[i] = round_float(b->hi[i] - b->lo[i]);
    }
    pov_recompute_bbox(ll, sz, M, p->pbb);
    p->pbox = b;
    p->kind = PK_TBOX;
}

/* POV-Ray's MTimesB(a, r): r becomes a r, each entry summed over k in order. */
static void pov_times_b(double a[4][4], double r[4][4])
{
    for (int j = 0; j < 4; j++) {
        double t[4] = {r[0][j], r[1][j], r[2][j], r[3][j]};
        for (int i = 0; i < 4; i++)
            r[i][j] = a[i][0] * t[0] + a[i][1] * t[1] + a[i][2] * t[2] + a[i][3] * t[3];
    }
}

/* v scaled by the reciprocal of its length (POV-Ray's VNormalize, VInverseScaleEq). */
static void pov_normalize(double v[3])
{
    double k = 1.0 / sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (int i = 0; i < 3; i++)
        v[i] *= k;
}

/* inv becomes the inverse of POV-Ray's Trans from Compute_Coordinate_Transform(origin, up,
 * radius, length) (up unit; Compute_Cylinder_Data and Compute_Cone_Data call it), then of
 * the export's transform m: the inverses compose as Compose_Transforms composes them
 * (MTimesB): the scale's (1 / radius, 1 / radius, 1 / length), then the rotation's (its
 * matrix transposed), then the translation's (its negation), then m's (a translation's
 * negation, or MInvers of the matrix).  An up within EPSILON of -z makes the rotation a
 * turn by acos(-1) about x, whose sine is not 0: the frame's y and z pick up parts of
 * 1e-16. */
/* POV-Ray's MTimesA(r, a): r becomes r a, each entry summed over k in order. */
static void pov_times_a(double r[4][4], double a[4][4])
{
    for (int i = 0; i < 4; i++) {
        double t[4] = {r[i][0], r[i][1], r[i][2], r[i][3]};
        for (int j = 0; j < 4; j++)
            r[i][j] = t[0] * a[0][j] + t[1] * a[1][j] + t[2] * a[2][j] + t[3] * a[3][j];
    }
}

/* Cone::Compute_BBox: the canonical box (-1, -1, dist) + (2, 2, 1 - dist), made in single
 * precision, through the Trans matrix fwd. */
static void pov_cone_bbox(double fwd[4][4], double dist, float obb[6])
{
    const float ll[3] = {-1.0f, -1.0f, (float)dist}, len[3] = {2.0f, 2.0f, (float)(1.0 - dist)};
    pov_recompute_bbox(ll, len, fwd, obb);
}

static void pov_frame(const double origin[3], const double up_in[3], double radius,
                      double length, const CsgMat4 *m, double inv[4][4], double fwd[4][4])
{
    double up[3] = {up_in[0], up_in[1], up_in[2]};
    memset(inv, 0, 16 * sizeof inv[0][0]);
    inv[0][0] = 1.0 / radius;
    inv[1][1] = 1.0 / radius;
    inv[2][2] = 1.0 / length;
    inv[3][3] = 1.0;
    double v[3] = {-up[1], up[0], 0.0};
    if (fabs(up[2]) > 1.0 - CSG_POV_EPSILON) {
        v[0] = 1.0;
        v[1] = 0.0;
        up[2] = up[2] < 0.0 ? -1.0 : 1.0;
    }
    pov_normalize(v);  /* Compute_Axis_Rotation_Transform */
    double cs = cos(acos(up[2])), sn = sin(acos(up[2]));
    double R[4][4] = {{v[0] * v[0] + cs * (1.0 - v[0] * v[0]), v[0] * v[1] * (1.0 - cs) + v[2] * sn,
                       v[0] * v[2] * (1.0 - cs) - v[1] * sn, 0.0},
                      {v[0] * v[1] * (1.0 - cs) - v[2] * sn, v[1] * v[1] + cs * (1.0 - v[1] * v[1]),
                       v[1] * v[2] * (1.0 - cs) + v[0] * sn, 0.0},
                      {v[0] * v[2] * (1.0 - cs) + v[1] * sn, v[1] * v[2] * (1.0 - cs) - v[0] * sn,
                       v[2] * v[2] + cs * (1.0 - v[2] * v[2]), 0.0},
                      {0.0, 0.0, 0.0, 1.0}};
    double Rt[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            Rt[i][j] = R[j][i];
    pov_times_b(Rt, inv);
    double t[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0},
                      {-origin[0], -origin[1], -origin[2], 1}};
    pov_times_b(t, inv);
    /* the forward matrix the same way (MTimesA): the scale, the rotation, the translation */
    memset(fwd, 0, 16 * sizeof fwd[0][0]);
    fwd[0][0] = radius;
    fwd[1][1] = radius;
    fwd[2][2] = length;
    fwd[3][3] = 1.0;
    pov_times_a(fwd, R);
    double tf[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0},
                       {origin[0], origin[1], origin[2], 1}};
    pov_times_a(fwd, tf);
    const double (*a)[4] = m->m;
    if (csg_mat4_moves_only(m)) {
        if (a[0][3] != 0 || a[1][3] != 0 || a[2][3] != 0) {
            double u[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0},
                              {-a[0][3], -a[1][3], -a[2][3], 1}};
            pov_times_b(u, inv);
            double uf[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0},
                               {a[0][3], a[1][3], a[2][3], 1}};
            pov_times_a(fwd, uf);
        }
    } else {
        double M[4][4], Mi[4][4];
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 3; j++)
                M[i][j] = a[j][i];
            M[i][3] = i == 3 ? 1.0 : 0.0;
        }
        pov_inverse(M, Mi);
        pov_times_b(Mi, inv);
        pov_times_a(fwd, M);
    }
}

/* What every PovCyl holds beside its frame: the band's sizes (pov_cyl_band: the constant
 * term's size from the box's centre and half diagonal), the caps' normals as Cone::Normal
 * makes them (canonical +z at z = 1, -z at the other end, through MTransNormal), and p
 * pointed at it. */
static void pov_frame_finish(CsgPrim *p, PovCyl *c)
{
    double mc = 0, ext = 0;
    for (int i = 0; i < 3; i++) {
        double mid = (p->box.lo[i] + p->box.hi[i]) / 2, half = (p->box.hi[i] - p->box.lo[i]) / 2;
        mc += mid * mid;
        ext += half * half;
    }
    double e = sqrt(mc) + sqrt(ext);
    c->ext = e;
    c->w = p->qnorm * 4 * e * e + fabs(p->Q[3][3]);
    for (int q = 0; q < 2; q++)
        for (int i = 0; i < 3; i++)
            c->cap[c->sf[q] - 1][i] = q ? -c->inv[i][2] : c->inv[i][2];
    p->pcyl = c;
}

void prim_pov_cyl(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, PovCyl *c)
{
    /* The export's cylinder { <0, 0, z0>, <0, 0, z1>, r } as POV-Ray 3.7.0 builds its Trans
     * (Parse_Cylinder, Compute_Cylinder_Data): the first point is its apex, the second its
     * base, so the axis apex - base points down -z, and the frame's origin is the base. */
    double h = n->u.cylinder.h, r = n->u.cylinder.r1;
    double z0 = n->u.cylinder.center ? -h / 2 : 0.0, z1 = z0 + h;
    double apex[3] = {0.0, 0.0, z0}, base[3] = {0.0, 0.0, z1}, up[3];
    for (int i = 0; i < 3; i++)
        up[i] = apex[i] - base[i];
    double len = sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]), k = 1.0 / len;
    for (int i = 0; i < 3; i++)
        up[i] *= k;
    double fwd[4][4];
    pov_frame(base, up, r, len, m, c->inv, fwd);
    c->cone = false;
    c->dist = 0.0;
    pov_cone_bbox(fwd, 0.0, c->obb);
    c->sf[0] = 1;  /* z = 1 is the apex's cap, plane 0 at z0; z = 0 plane 1 */
    c->sf[1] = 2;
    /* POV-Ray's "parallel" a_p <= EPSILON, a_p = (a / r^2) / (a / r^2 + D_z^2) with D_z^2
     * at most |M^-1|^2 |d|^2 / h'^2, within 4 times that bound (and wherever the world test
     * takes a as zero) */
    double inv[4][4], fro = 0;
    if (prim_affine_inverse(m, inv))
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                fro += inv[i][j] * inv[i][j];
    double par = 4 * CSG_POV_EPSILON * r * r * fro / (len * len);
    c->par = par > 2 * p->lin_eps ? par : 2 * p->lin_eps;
    pov_frame_finish(p, c);
}

bool prim_pov_cone(const CsgNode *n, const CsgMat4 *m, CsgPrim *p, PovCyl *c)
{
    /* The export's cone { <0, 0, z0>, r1, <0, 0, z1>, r2 } as Compute_Cone_Data builds it:
     * apex the first point with radius r1, base the second; the ends swapped (and the axis
     * turned) where the apex's radius is the smaller, so the bigger end is the apex; the
     * origin at the tip, tmpf = base radius * length / (difference of the radii) behind the
     * base; the frame scaled by the apex's radius and the length tip to apex, tlen; dist =
     * tmpf / tlen.  Radii within EPSILON (also relatively, as POV-Ray tests it) make POV-Ray
     * take a cylinder: then nothing here. */
    double h = n->u.cylinder.h;
    double z0 = n->u.cylinder.center ? -h / 2 : 0.0, z1 = z0 + h;
    double apex[3] = {0.0, 0.0, z0}, base[3] = {0.0, 0.0, z1}, axis[3];
    double ra = n->u.cylinder.r1, rb = n->u.cylinder.r2;
    for (int i = 0; i < 3; i++)
        axis[i] = apex[i] - base[i];
    double len = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    if (!(len >= CSG_POV_EPSILON) || fabs(ra - rb) < CSG_POV_EPSILON)
        return false;
    double k = 1.0 / len;
    for (int i = 0; i < 3; i++)
        axis[i] *= k;
    bool swap = ra < rb;
    if (swap) {
        for (int i = 0; i < 3; i++) {
            double x = base[i];
            base[i] = apex[i];
            apex[i] = x;
            axis[i] *= -1.0;
        }
        double x = rb;
        rb = ra;
        ra = x;
    }
    double tmpf = rb * len / (ra - rb), origin[3];
    for (int i = 0; i < 3; i++)
        origin[i] = base[i] - axis[i] * tmpf;
    double tlen = tmpf + len;
    if ((ra - rb) * len / tlen < CSG_POV_EPSILON)
        return false;
    double fwd[4][4];
    pov_frame(origin, axis, ra, tlen, m, c->inv, fwd);
    c->cone = true;
    c->dist = tmpf / tlen;
    pov_cone_bbox(fwd, c->dist, c->obb);
    c->sf[0] = swap ? 2 : 1;  /* z = 1, the bigger end: plane 0 at z0 unless swapped */
    c->sf[1] = swap ? 1 : 2;
    /* POV-Ray's "parallel" |a_p| < EPSILON, a_p = (D_x^2 + D_y^2 - D_z^2) / |D|^2 for the
     * canonical direction D = d M^-1 (not yet unit), where the world's a = lambda (D_x^2 +
     * D_y^2 - D_z^2), the same quadratic form up to the factor lambda: so |a| < EPSILON
     * lambda |D|^2 <= EPSILON lambda |M^-1|^2 |d|^2, within 4 times that bound (and wherever
     * the world test takes a as zero).  lambda from the axis whose form is largest. */
    double lambda = 0, best = 0, fro = 0;
    for (int i = 0; i < 3; i++) {
        double f = c->inv[i][0] * c->inv[i][0] + c->inv[i][1] * c->inv[i][1] -
                   c->inv[i][2] * c->inv[i][2];
        if (fabs(f) > best) {
            best = fabs(f);
            lambda = p->Q[i][i] / f;
        }
        for (int j = 0; j < 3; j++)
            fro += c->inv[i][j] * c->inv[i][j];
    }
    double par = 4 * CSG_POV_EPSILON * fabs(lambda) * fro;
    c->par = par > 2 * p->lin_eps ? par : 2 * p->lin_eps;
    pov_frame_finish(p, c);
    return true;
}

void prim_pov_bounds(const CsgNode *n, const CsgMat4 *m, CsgPrim *p)
{
    if (p->pcyl) {  /* Cone::Compute_BBox, done with the frame */
        memcpy(p->pob, p->pcyl->obb, sizeof p->pob);
        p->has_pob = true;
    } else if (p->kind == PK_TBOX) {  /* prim_pov_box's, Box::Compute_BBox through Trans */
        memcpy(p->pob, p->pbb, sizeof p->pob);
        p->has_pob = true;
    } else if (p->kind == PK_BOX && csg_mat4_moves_only(m)) {
        /* Box::Translate moves the corners; Compute_BBox: the lower one and their
         * difference, each made single */
        for (int i = 0; i < 3; i++) {
            p->pob[i] = round_float(p->box.lo[i]);
            p->pob[3 + i] = round_float(p->box.hi[i] - p->box.lo[i]);
        }
        p->has_pob = true;
    } else if (p->kind == PK_SPHERE && csg_mat4_moves_only(m) &&
               (n->kind == CSG_SPHERE || n->kind == CSG_ELLIPSOID)) {
        /* the export's sphere { <0, 0, 0>, r translate t }: Sphere::Translate moves the
         * centre; Compute_BBox: centre - r and 2 r, each made single */
        double r = n->kind == CSG_SPHERE ? n->u.sphere.r : n->u.ellipsoid.r[0];
        for (int i = 0; i < 3; i++) {
            p->pob[i] = round_float(m->m[i][3] - r);
            p->pob[3 + i] = round_float(2.0 * r);
        }
        p->has_pob = true;
    }
}

/* POV-Ray's test of a top-level object's single-precision bounding box before the object
 * (ObjectBase::Intersect_BBox, as FindIntersection makes it for every object but boxes,
 * spheres, planes, polynomials and triangles): the origin and 1 / d in single precision,
 * the axes x, y, z each narrowing [tmin, tmax] in single precision, the near face chosen by
 * the sign of 1 / d; a hit where tmin < the nearest so far (no limit here) and tmax >
 * MIN_ISECT_DEPTH.  A ray with d_x = 0 whose origin lies on an x face gets 0 * inf = NaN
 * there, which fails every later comparison, so it misses the object (on y or z the NaN
 * only leaves [tmin, tmax] as it was). */
bool prim_pov_object_bbox(const float obb[6], const KRay *kr)
{
    float o[3], inv[3], lo[3], hi[3];
    for (int i = 0; i < 3; i++) {
        o[i] = round_float(kr->r.o[i]);
        inv[i] = round_float(1.0 / kr->r.d[i]);
        lo[i] = obb[i];
        hi[i] = obb[i] + obb[3 + i];
    }
    float tn[3], tf[3];
    for (int i = 0; i < 3; i++) {
        bool neg = inv[i] < 0.0f;
        tn[i] = ((neg ? hi : lo)[i] - o[i]) * inv[i];
        tf[i] = ((neg ? lo : hi)[i] - o[i]) * inv[i];
    }
    float tmin = tn[0], tmax = tf[0];
    for (int i = 1; i < 3; i++) {
        if (tmin > tf[i] || tn[i] > tmax)
            return false;
        if (tn[i] > tmin)
            tmin = tn[i];
        if (tf[i] < tmax)
            tmax = tf[i];
    }
    return tmin < INFINITY && tmax > (float)CSG_POV_MIN_ISECT_DEPTH;
}
