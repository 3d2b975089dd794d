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

/* The world's bounds as a finite box: an unbounded axis is taken at its finite end, or at 0.
 * Returns false for an empty world. */
static bool finite_bounds(const CsgWorld *w, double lo[3], double hi[3])
{
    if (!w)
        return false;
    CsgBox b = csg_world_bounds(w);
    for (int i = 0; i < 3; i++) {
        if (!(b.lo[i] <= b.hi[i]))
            return false;
        lo[i] = isfinite(b.lo[i]) ? b.lo[i] : isfinite(b.hi[i]) ? b.hi[i] : 0.0;
        hi[i] = isfinite(b.hi[i]) ? b.hi[i] : isfinite(b.lo[i]) ? b.lo[i] : 0.0;
    }
    return true;
}

/* --autocenter moves the view (eye with it) to the bounds' centre; --viewall sets the
 * distance to R / sin(fov/2), R the bounds' radius plus their centre's offset.  An empty
 * scene is seen from 140 units. */
static void frame(const CsgWorld *w, Look *lk)
{
    double lo[3], hi[3], mid[3] = {0, 0, 0}, half = 0.0, back[3];
    bool have = finite_bounds(w, lo, hi);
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
    if ((lk.viewall || lk.autocenter) && v3_len(dv) > RENDER_VEC_EPS)
        frame(w, &lk);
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
