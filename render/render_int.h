/* render_int.h - private to render/: vector helpers, the resolved scene every ray reads
 * (lights, scheme, finish defaults), the per-thread tracer, and the functions the files of
 * render/ share.  Public declarations are in render.h. */
#ifndef QCSG_RENDER_INT_H
#define QCSG_RENDER_INT_H

#include "render.h"
#include "render_tol.h"

#include <math.h>
#include <string.h>

/* ---- small vectors (world units; double, as POV-Ray's geometry) -------------------------- */

static inline double v3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static inline double v3_len(const double a[3])
{
    return sqrt(v3_dot(a, a));
}
static inline void v3_sub(const double a[3], const double b[3], double out[3])
{
    out[0] = a[0] - b[0];
    out[1] = a[1] - b[1];
    out[2] = a[2] - b[2];
}
static inline void v3_scale(const double a[3], double k, double out[3])
{
    out[0] = a[0] * k;
    out[1] = a[1] * k;
    out[2] = a[2] * k;
}
/* out may alias a or b. */
static inline void v3_cross(const double a[3], const double b[3], double out[3])
{
    double x = a[1] * b[2] - a[2] * b[1];
    double y = a[2] * b[0] - a[0] * b[2];
    double z = a[0] * b[1] - a[1] * b[0];
    out[0] = x;
    out[1] = y;
    out[2] = z;
}
/* Unit vector along a, dividing by the length: qcsg's own vectors (the camera's frame, the
 * default lights), whose bits are exported; a zero vector stays zero.  out may alias a. */
static inline void v3_norm(const double a[3], double out[3])
{
    double l = v3_len(a);
    if (l > 0) {
        out[0] = a[0] / l;
        out[1] = a[1] / l;
        out[2] = a[2] / l;
    } else {
        out[0] = out[1] = out[2] = 0.0;
    }
}

/* Unit vector along a as POV-Ray's VNormalize makes it, for the rays POV-Ray builds itself
 * (camera and reflected rays): scaled by the reciprocal of the length.  Dividing differs in
 * the last bit now and then, which decides rays through an edge. */
static inline void v3_norm_pov(const double a[3], double out[3])
{
    double l = v3_len(a);
    if (l > 0) {
        double k = 1.0 / l;
        out[0] = a[0] * k;
        out[1] = a[1] * k;
        out[2] = a[2] * k;
    } else {
        out[0] = out[1] = out[2] = 0.0;
    }
}

/* A value as POV-Ray stores finish terms and colours: single precision. */
static inline double as_float(double x)
{
    return (double)(float)x;
}

/* ---- diagnostics (diag.c) ------------------------------------------------------------------ */

/* Sends a formatted error to d and returns code. */
int rdiag_error(RenderDiag *d, int code, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
void rdiag_warn(RenderDiag *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A warning about what is at place where of the script (csg_node_place, csg_light_place). */
void rdiag_warn_at(RenderDiag *d, CsgPlace where, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* A note: shown, not counted, so --strict lets it pass. */
void rdiag_note(RenderDiag *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* ---- the resolved scene ---------------------------------------------------------------------- */

/* A finish with every term present (POV-Ray's or the scheme's defaults filled in), each
 * already rounded to single precision as POV-Ray stores it. */
typedef struct Finish {
    double ambient, diffuse, brilliance, phong, phong_size, specular;
    double roughness_exp;   /* 1/roughness, the exponent of the specular term */
    double metallic, reflection;
} Finish;

typedef struct Light {
    bool parallel, shadowless;
    double pos[3];          /* point light: its location */
    double dir[3];          /* parallel light: unit vector towards the light */
    double color[3];
    double fade_distance, fade_power;
    CsgPlace at;            /* its light() call, for messages (none for a default light) */
} Light;

/* Everything a ray needs, read-only while tracing (shared by every thread). */
typedef struct Setup {
    const CsgWorld *world;
    const RenderCamera *cam;
    const Light *lights;
    size_t nlights;
    double background[3];
    double ambient_light[3];     /* POV-Ray's global ambient_light, rgb 1 */
    double face[3], cut[3];      /* colours of surfaces without one (scheme), linear */
    Finish finish;               /* terms a material leaves unset */
    int max_level;
    double adc;
    int width, height;
    bool want_aux;               /* keep depth, normal and id of the first hit */
} Setup;

/* Lights that get a shadow cache (csg_world_occluded_hint); the others' shadow rays go
 * without.  A hint is 4 bytes, and scenes rarely have more lights than this. */
enum { RENDER_SHADOW_HINTS = 16 };

/* One thread's state: kernel scratch and counters.  Nothing is allocated per ray. */
typedef struct Tracer {
    const Setup *s;
    CsgScratch scratch;
    CsgScratch more[3];   /* with scratch, one per ray of a four-ray packet */
    CsgStats kst;
    uint32_t shadow_hint[RENDER_SHADOW_HINTS]; /* per light: the solid that blocked its last
                                                  blocked shadow ray (0 at the start: none) */
    uint64_t camera_rays, reflected_rays, shadow_rays, shadow_blocked;
} Tracer;

/* What one camera sample sees. */
typedef struct Sample {
    double rgb[3];
    double depth;            /* INFINITY on a miss */
    double normal[3];
    uint32_t id;
} Sample;

/* ---- functions shared inside render/ ------------------------------------------------------- */

/* The screen y0 (0.5 at the top edge, -0.5 at the bottom) of a sample y pixels from the top
 * (a pixel centre is j + 0.5), rounded as POV-Ray computes it: ((H - 1) - (y - 1)) / H - 0.5.
 * The same value as 0.5 - y / H, but about half of the rows differ in the last bit. */
static inline double screen_y0(double y, int height)
{
    return ((height - 1) - (y - 1.0)) / height - 0.5;
}
/* render_camera_ray, inline for the tile loop (camera.c's definition calls it). */
static inline void camera_ray(const RenderCamera *c, double x0, double y0, CsgRay *out)
{
    if (c->orthographic) {
        for (int i = 0; i < 3; i++)
            out->o[i] = c->location[i] + x0 * c->right[i] + y0 * c->up[i];
        v3_norm_pov(c->direction, out->d);
        return;
    }
    memcpy(out->o, c->location, sizeof out->o);
    double v[3];
    for (int i = 0; i < 3; i++)
        v[i] = c->direction[i] + x0 * c->right[i] + y0 * c->up[i];
    v3_norm_pov(v, out->d);
}
/* camera_ray for a perspective camera in two steps, for a tile: the part of the direction
 * that depends on x0 alone (col), computed once per column, then a pixel's ray from it.  The
 * same operations in the same order: (direction + x0 right) + y0 up. */
static inline void camera_col(const RenderCamera *c, double x0, double col[3])
{
    for (int i = 0; i < 3; i++)
        col[i] = c->direction[i] + x0 * c->right[i];
}
static inline void camera_ray_col(const RenderCamera *c, const double col[3], double y0,
                                  CsgRay *out)
{
    memcpy(out->o, c->location, sizeof out->o);
    double v[3];
    for (int i = 0; i < 3; i++)
        v[i] = col[i] + y0 * c->up[i];
    v3_norm_pov(v, out->d);
}
/* camera.c: the camera's unit screen axes: right, up, and back (towards the viewer). */
void camera_frame(const RenderCamera *c, double right[3], double up[3], double back[3]);

/* scheme.c: the setup of scene s for rendering: lights (the scene's or the default set),
 * background, scheme colours and finish.  lights must have room for max(s->nlights, 2). */
void setup_scene(const CsgScene *s, const CsgWorld *w, const RenderCamera *c, Light *lights,
                 Setup *out);
/* POV-Ray's decode of an srgb literal, in single precision as POV-Ray computes it. */
double srgb_decode(double c);
/* The finish of a material, the setup's defaults filling unset terms. */
void finish_of(const Setup *s, const CsgMaterial *m, Finish *out);

/* trace.c: traces the camera ray r; fills out (aux fields only if the setup wants them). */
void trace_camera_ray(Tracer *t, const CsgRay *r, Sample *out);
/* trace_camera_ray's colour alone, for a setup that wants no aux fields. */
void trace_camera_rgb(Tracer *t, const CsgRay *r, float out[3]);
/* trace_camera_rgb for n <= RENDER_TILE neighbouring camera rays (a row of a tile), into
 * out[0 .. n): their first hits first, four at a time (csg_world_first_hit4), then the row
 * shaded light by light, each light's shadow rays four at a time
 * (csg_world_occluded_hint4), then the reflections.  The colours are trace_camera_rgb's;
 * the shadow rays' counters can differ (four rays share the shadow cache's hint). */
void trace_camera_row(Tracer *t, const CsgRay *r, int n, float *const *out);
/* Do the n camera rays from eye within the cone over dirs[0..3] (csg_world_cone_misses)
 * certainly all miss?  Then they are counted as traced, and each one's colour is the
 * background, as trace_camera_row would give it. */
bool trace_cone_misses(Tracer *t, const double eye[3], const double *const dirs[4], int n);

#endif
