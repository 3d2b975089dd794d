/* camera.c - cameras with POV-Ray's semantics: a camera { } block processed in POV-Ray's fixed
 * order (reference §2.2), the eye/target form qcsg's camera() and OpenSCAD use, and the
 * pixel-centre ray.  The first step of the pipeline inside render/: everything else starts
 * from the rays made here. */
#include "render_int.h"

#include <math.h>
#include <string.h>

/* Step 3 of POV-Ray's camera processing, look_at: the vectors turn to face at, keeping their
 * lengths; right keeps its handedness through h = (up x direction) . right. */
static int pov_look_at(const double loc[3], const double at[3], const double sky[3],
                       double dir[3], double up[3], double right[3], RenderDiag *d)
{
    double dlen = v3_len(dir), ulen = v3_len(up), rlen = v3_len(right), t[3];
    v3_cross(up, dir, t);
    double h = v3_dot(t, right);
    double dh[3], rh[3], uh[3];
    v3_sub(at, loc, dh);
    if (!(v3_len(dh) > 0))
        return rdiag_error(d, RENDER_EX_SCENE, "camera look_at is the camera location");
    v3_norm(dh, dh);
    v3_cross(sky, dh, rh);
    if (!(v3_len(rh) > RENDER_VEC_EPS)) {
        rdiag_warn(d, "camera sky is parallel to the view direction: keeping the old right "
                   "vector");
        v3_norm(right, rh);
    } else {
        v3_norm(rh, rh);
    }
    v3_cross(dh, rh, uh);
    v3_scale(dh, dlen, dir);
    v3_scale(uh, ulen, up);
    v3_scale(rh, h > 0 ? rlen : -rlen, right);
    return RENDER_OK;
}

/* POV-Ray's processing of a camera block: 1. vectors, 2. angle, 3. look_at, 4. orthographic
 * sizing.  (Transforms inside the block would come last; the scene model has none.) */
int render_camera_pov(const RenderPovCamera *c, RenderCamera *out, RenderDiag *d)
{
    double loc[3] = {0, 0, 0}, dir[3] = {0, 0, 1}, up[3] = {0, 1, 0};
    double right[3] = {RENDER_POV_RIGHT, 0, 0}, sky[3] = {0, 1, 0}, at[3] = {0, 0, 1};
    if (c->has_location) memcpy(loc, c->location, sizeof loc);
    if (c->has_direction) memcpy(dir, c->direction, sizeof dir);
    if (c->has_up) memcpy(up, c->up, sizeof up);
    if (c->has_right) memcpy(right, c->right, sizeof right);
    if (c->has_sky) memcpy(sky, c->sky, sizeof sky);
    if (c->has_look_at) memcpy(at, c->look_at, sizeof at);
    if (c->has_angle) {
        if (!(c->angle > 0 && c->angle < 180))
            return rdiag_error(d, RENDER_EX_SCENE, "camera angle %g is not between 0 and 180 "
                               "degrees", c->angle);
        double dl = v3_len(dir);
        if (!(dl > 0))
            return rdiag_error(d, RENDER_EX_SCENE, "camera direction is a zero vector");
        v3_scale(dir, 0.5 * v3_len(right) / tan(c->angle * M_PI / 360.0) / dl, dir);
    }
    if (c->has_look_at) {
        int rc = pov_look_at(loc, at, sky, dir, up, right, d);
        if (rc)
            return rc;
    }
    if (c->orthographic && ((!c->has_up && !c->has_right) || c->has_angle)) {
        double t[3];
        v3_sub(at, loc, t);
        double k = v3_len(t) / v3_len(dir);
        v3_scale(right, k, right);
        v3_scale(up, k, up);
    }
    out->orthographic = c->orthographic;
    memcpy(out->location, loc, sizeof loc);
    memcpy(out->direction, dir, sizeof dir);
    memcpy(out->up, up, sizeof up);
    memcpy(out->right, right, sizeof right);
    return RENDER_OK;
}

static bool finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* The unit view direction f, screen right r and screen up u of a camera at eye looking at
 * target with sky up.  A sky along the view is replaced (with a note) by the world axis least
 * aligned with the view, y before x before z on a tie: so a view straight down or up the
 * default +Z has +Y up, as in OpenSCAD. */
static int look_axes(const double eye[3], const double target[3], const double sky[3],
                     double f[3], double r[3], double u[3], RenderDiag *d)
{
    if (!finite3(eye) || !finite3(target) || !finite3(sky))
        return rdiag_error(d, RENDER_EX_SCENE, "camera vectors must be finite numbers");
    v3_sub(target, eye, f);
    if (!(v3_len(f) > RENDER_VEC_EPS))
        return rdiag_error(d, RENDER_EX_SCENE, "the camera's eye and centre are the same "
                           "point: there is no view direction");
    v3_norm(f, f);
    if (!(v3_len(sky) > RENDER_VEC_EPS))
        return rdiag_error(d, RENDER_EX_SCENE, "the camera's up vector is a zero vector");
    v3_cross(f, sky, r);
    if (!(v3_len(r) > RENDER_VEC_EPS * v3_len(sky))) {
        double alt[3] = {0, 0, 0};
        int k = fabs(f[1]) <= fabs(f[0]) && fabs(f[1]) <= fabs(f[2]) ? 1
                : fabs(f[0]) <= fabs(f[2]) ? 0 : 2;
        alt[k] = 1;
        rdiag_note(d, "the camera looks along its up vector: using [%g, %g, %g] as up",
                   alt[0], alt[1], alt[2]);
        v3_cross(f, alt, r);
    }
    v3_norm(r, r);
    v3_cross(r, f, u);
    return RENDER_OK;
}

/* The explicit-vector form of reference §2.4: f = normalize(target - eye), r = normalize(f x
 * sky), u = r x f; direction f*L with L = 0.5/tan(vfov/2), up u, right r*aspect.  An
 * orthographic camera has direction f, up u*height and right r*height*aspect. */
int render_camera_look(const double eye[3], const double target[3], const double sky[3],
                       double vfov, bool orthographic, double ortho_height, double aspect,
                       RenderCamera *out, RenderDiag *d)
{
    double f[3] = {0, 0, 0}, r[3] = {0, 0, 0}, u[3] = {0, 0, 0};
    int rc = look_axes(eye, target, sky, f, r, u, d);
    if (rc)
        return rc;
    if (!(aspect > 0) || !isfinite(aspect))
        return rdiag_error(d, RENDER_EX_SCENE, "the image aspect ratio is not positive");
    if (orthographic && (!(ortho_height > 0) || !isfinite(ortho_height)))
        return rdiag_error(d, RENDER_EX_SCENE, "the orthographic view height %g is not "
                           "positive", ortho_height);
    if (!orthographic && !(vfov > 0 && vfov < 180))
        return rdiag_error(d, RENDER_EX_SCENE, "the camera's field of view %g is not between "
                           "0 and 180 degrees", vfov);
    out->orthographic = orthographic;
    memcpy(out->location, eye, sizeof out->location);
    double h = orthographic ? ortho_height : 1.0;
    v3_scale(f, orthographic ? 1.0 : 0.5 / tan(vfov * M_PI / 360.0), out->direction);
    v3_scale(u, h, out->up);
    v3_scale(r, h * aspect, out->right);
    return RENDER_OK;
}

void render_camera_ray(const RenderCamera *c, double x0, double y0, CsgRay *out)
{
    camera_ray(c, x0, y0, out);
}

/* The camera's unit screen axes: right, up, and back (towards the viewer). */
void camera_frame(const RenderCamera *c, double right[3], double up[3], double back[3])
{
    v3_norm(c->right, right);
    v3_norm(c->up, up);
    v3_norm(c->direction, back);
    v3_scale(back, -1.0, back);
}
