/* view.c - OpenSCAD's view of a scene (reference §18): the default gimbal rotation
 * [55, 0, 25] with a vertical field of view of 22.5 degrees, --camera in its gimbal and
 * eye/centre forms, --viewall and --autocenter from the world's bounds, --projection; or the
 * scene's own camera().  The result is a POV-Ray camera (camera.c). */
#include "render_int.h"

#include <string.h>

void render_view_init(RenderView *v)
{
    memset(v, 0, sizeof *v);
    v->kind = RENDER_VIEW_SCENE;
    v->viewall = v->autocenter = v->projection = -1;
}

/* A view being worked out: look from eye at centre with sky up. */
typedef struct Look {
    double eye[3], centre[3], sky[3];
    double fov;        /* vertical, degrees */
    bool ortho;
    double height;     /* orthographic view height; 0: from the distance, as OpenSCAD */
    bool viewall, autocenter;
} Look;

static double rad(double deg)
{
    return deg * M_PI / 180.0;
}

/* OpenSCAD's gimbal camera: the frame Rz(rz) Ry(ry) Rx(rx) applied to a camera at distance
 * dist up the z axis, screen up +y: for ry = 0 the eye is centre + dist (sin rx sin rz,
 * -sin rx cos rz, cos rx) and up (-cos rx sin rz, cos rx cos rz, sin rx). */
static void gimbal(const double v[7], Look *lk)
{
    double cx = cos(rad(v[3])), sx = sin(rad(v[3])), cy = cos(rad(v[4])), sy = sin(rad(v[4]));
    double cz = cos(rad(v[5])), sz = sin(rad(v[5]));
    /* columns 1 (y) and 2 (z) of Rz Ry Rx */
    double ycol[3] = {cz * sy * sx - sz * cx, sz * sy * sx + cz * cx, cy * sx};
    double zcol[3] = {cz * sy * cx + sz * sx, sz * sy * cx - cz * sx, cy * cx};
    for (int i = 0; i < 3; i++) {
        lk->centre[i] = v[i];
        lk->eye[i] = v[i] + v[6] * zcol[i];
        lk->sky[i] = ycol[i];
    }
}

static void from_scene(const CsgCamera *c, Look *lk)
{
    memcpy(lk->eye, c->eye, sizeof lk->eye);
    memcpy(lk->centre, c->look_at, sizeof lk->centre);
    memcpy(lk->sky, c->up, sizeof lk->sky);
    lk->ortho = c->kind == CSG_CAMERA_ORTHOGRAPHIC;
    if (lk->ortho)
        lk->height = c->fov > 0 ? c->fov : 0.0;
    else
        lk->fov = c->fov;
}

/* ---- OpenSCAD's bounding box for framing ------------------------------------------------
 * OpenSCAD frames the boxes of the solids that appear positively in its normal form (a sum
 * of products): every child of a union or an intersection counts (an intersection's box is
 * the union of its children's, not their overlap), a difference's subtracted children do not
 * (their own subtracted children count again).  Unbounded solids (planes, quadrics) have no
 * box and are left out.  Each box is that of the solid's local extent under its transform. */

typedef struct Bounds { double lo[3], hi[3]; bool any; } Bounds;

/* A solid whose box goes to infinity or NaN under its transform (a rotation by a NaN angle,
 * which OpenSCAD warns of and keeps) is left out, as the world leaves the solid out: framing
 * it would give the camera no position. */
static void extend_local(Bounds *b, const CsgMat4 *m, const double lo[3], const double hi[3])
{
    double w[8][3];
    for (int c = 0; c < 8; c++) {
        double p[3] = {c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]};
        for (int i = 0; i < 3; i++) {
            w[c][i] = m->m[i][0] * p[0] + m->m[i][1] * p[1] + m->m[i][2] * p[2] + m->m[i][3];
            if (!isfinite(w[c][i]))
                return;
        }
    }
    for (int c = 0; c < 8; c++) {
        for (int i = 0; i < 3; i++) {
            if (!b->any || w[c][i] < b->lo[i]) b->lo[i] = w[c][i];
            if (!b->any || w[c][i] > b->hi[i]) b->hi[i] = w[c][i];
        }
        b->any = true;
    }
}

static bool hyperboloid_extent(const CsgNode *n, double lo[3], double hi[3])
{
    double r = n->u.hyperboloid.r, c = n->u.hyperboloid.c, h = n->u.hyperboloid.h;
    if (!n->u.hyperboloid.bounded || !isfinite(h) || !(h > 0) || !(c > 0))
        return false;
    double e = h / 2 / c, zc = n->u.hyperboloid.center ? 0.0 : h / 2;
    double rm = n->u.hyperboloid.sheets == 2 ? r * sqrt(e * e > 1 ? e * e - 1 : 0)
                                              : r * sqrt(1 + e * e);
    lo[0] = lo[1] = -rm;
    hi[0] = hi[1] = rm;
    lo[2] = zc - h / 2;
    hi[2] = zc + h / 2;
    return true;
}

/* The local extent of a solid; false for an unbounded or empty one. */
static bool local_extent(const CsgNode *n, double lo[3], double hi[3])
{
    switch (n->kind) {
    case CSG_CUBE:
        for (int i = 0; i < 3; i++) {
            lo[i] = n->u.cube.center ? -n->u.cube.size[i] / 2 : 0.0;
            hi[i] = lo[i] + n->u.cube.size[i];
        }
        return true;
    case CSG_SPHERE:
    case CSG_ELLIPSOID:
        for (int i = 0; i < 3; i++) {
            hi[i] = n->kind == CSG_SPHERE ? n->u.sphere.r : n->u.ellipsoid.r[i];
            lo[i] = -hi[i];
        }
        return true;
    case CSG_CYLINDER: {
        double r = fmax(n->u.cylinder.r1, n->u.cylinder.r2), h = n->u.cylinder.h;
        lo[0] = lo[1] = -r;
        hi[0] = hi[1] = r;
        lo[2] = n->u.cylinder.center ? -h / 2 : 0.0;
        hi[2] = lo[2] + h;
        return true;
    }
    case CSG_PARABOLOID:
        if (!n->u.paraboloid.bounded)
            return false;
        lo[0] = lo[1] = -n->u.paraboloid.r;
        hi[0] = hi[1] = n->u.paraboloid.r;
        lo[2] = 0.0;
        hi[2] = n->u.paraboloid.h;
        return true;
    case CSG_HYPERBOLOID:
        return hyperboloid_extent(n, lo, hi);
    case CSG_POLYHEDRON:
        for (size_t k = 0; k < n->u.poly.npoints; k++)
            for (int i = 0; i < 3; i++) {
                double v = n->u.poly.points[3 * k + (size_t)i];
                if (k == 0 || v < lo[i]) lo[i] = v;
                if (k == 0 || v > hi[i]) hi[i] = v;
            }
        return n->u.poly.npoints > 0;
    default:
        return false;  /* planes and general quadrics are unbounded */
    }
}

static bool finite_box(const double lo[3], const double hi[3])
{
    for (int i = 0; i < 3; i++)
        if (!(lo[i] <= hi[i]) || !isfinite(lo[i]) || !isfinite(hi[i]))
            return false;
    return true;
}

static void walk_bounds(const CsgNode *n, const CsgMat4 *m, bool positive, Bounds *b)
{
    if (n->flags & CSG_FLAG_BACKGROUND)
        return;
    if (csg_kind_is_solid(n->kind)) {
        double lo[3], hi[3];
        if (positive && local_extent(n, lo, hi) && finite_box(lo, hi))
            extend_local(b, m, lo, hi);
        return;
    }
    CsgMat4 mm = *m;
    if (n->kind == CSG_TRANSFORM)
        csg_mat4_mul(m, n->u.matrix, &mm);
    for (size_t i = 0; i < n->count; i++) {
        bool sub = n->kind == CSG_DIFFERENCE && i > 0;
        walk_bounds(n->children[i], &mm, sub ? !positive : positive, b);
    }
}

/* OpenSCAD's framing box of the scene (resize() is framed at its children's size); false
 * when no bounded solid appears positively. */
static bool scene_bounds(const CsgScene *s, double lo[3], double hi[3])
{
    Bounds b;
    memset(&b, 0, sizeof b);
    CsgMat4 id;
    csg_mat4_identity(&id);
    for (size_t i = 0; i < s->count; i++)
        walk_bounds(s->roots[i], &id, true, &b);
    memcpy(lo, b.lo, sizeof b.lo);
    memcpy(hi, b.hi, sizeof b.hi);
    return b.any;
}

/* --autocenter moves the view (eye with it) to the bounds' centre; --viewall sets the
 * distance to R / sin(fov/2), R the bounds' radius plus their centre's offset.  An empty
 * scene is seen from 140 units. */
static void frame(const CsgScene *s, Look *lk)
{
    double lo[3], hi[3], mid[3] = {0, 0, 0}, half = 0.0, back[3];
    bool have = scene_bounds(s, lo, hi);
    if (have) {
        double diag[3];
        for (int i = 0; i < 3; i++) {
            mid[i] = (lo[i] + hi[i]) / 2;
            diag[i] = hi[i] - lo[i];
        }
        half = v3_len(diag) / 2;
    }
    v3_sub(lk->eye, lk->centre, back);
    if (lk->autocenter)
        memcpy(lk->centre, mid, sizeof mid);
    double dist = v3_len(back);
    if (lk->viewall) {
        double off[3];
        v3_sub(mid, lk->centre, off);
        double r = v3_len(off) + half;
        dist = have && r > 0 ? r / sin(rad(lk->fov) / 2) : RENDER_OSCAD_EMPTY_DIST;
    }
    v3_norm(back, back);
    for (int i = 0; i < 3; i++)
        lk->eye[i] = lk->centre[i] + dist * back[i];
}

int render_camera_resolve(const CsgScene *s, const CsgWorld *w, const RenderView *v, int width,
                          int height, RenderCamera *out, RenderDiag *d)
{
    (void)w;  /* framing follows OpenSCAD's rule on the scene tree, not the exact bounds */
    Look lk;
    memset(&lk, 0, sizeof lk);
    lk.fov = RENDER_OSCAD_FOV;
    lk.sky[2] = 1.0;
    bool deflt = false;
    if (v->kind == RENDER_VIEW_GIMBAL) {
        gimbal(v->v, &lk);
    } else if (v->kind == RENDER_VIEW_VECTOR) {
        memcpy(lk.eye, v->v, sizeof lk.eye);
        memcpy(lk.centre, v->v + 3, sizeof lk.centre);
    } else if (s->has_camera) {
        from_scene(&s->camera, &lk);
    } else {
        double def[7] = {0, 0, 0, RENDER_OSCAD_RX, RENDER_OSCAD_RY, RENDER_OSCAD_RZ,
                         RENDER_OSCAD_EMPTY_DIST};
        gimbal(def, &lk);
        deflt = true;
    }
    lk.viewall = v->viewall < 0 ? deflt : v->viewall > 0;
    lk.autocenter = v->autocenter < 0 ? deflt : v->autocenter > 0;
    if (v->projection >= 0) {
        if (lk.ortho != (v->projection == 1))
            lk.height = 0.0;
        lk.ortho = v->projection == 1;
    }
    if (!(lk.fov > 0 && lk.fov < 180))
        return rdiag_error(d, RENDER_EX_SCENE, "the camera's field of view %g is not between "
                           "0 and 180 degrees", lk.fov);
    double dv[3];
    v3_sub(lk.eye, lk.centre, dv);
    if ((lk.viewall || lk.autocenter) && v3_len(dv) > RENDER_VEC_EPS) {
        frame(s, &lk);
        if (!isfinite(lk.eye[0]) || !isfinite(lk.eye[1]) || !isfinite(lk.eye[2]) ||
            !isfinite(lk.centre[0]) || !isfinite(lk.centre[1]) || !isfinite(lk.centre[2]))
            return rdiag_error(d, RENDER_EX_SCENE, "the scene is too large to frame: the "
                               "camera's distance overflows (give a camera() or --camera)");
    }
    if (lk.ortho && !(lk.height > 0)) {
        v3_sub(lk.eye, lk.centre, dv);
        lk.height = 2.0 * v3_len(dv) * tan(rad(lk.fov) / 2);
    }
    if (width < 1 || height < 1)
        return rdiag_error(d, RENDER_EX_USAGE, "image size %dx%d is not positive", width,
                           height);
    return render_camera_look(lk.eye, lk.centre, lk.sky, lk.fov, lk.ortho, lk.height,
                              (double)width / height, out, d);
}
