/* trace.c - one ray's colour: the first hit from the kernel, POV-Ray 3.7's shading of it
 * (reference §6-§9: ambient, per light diffuse + phong + specular with metallic tint, hard
 * shadows, fade), mirror reflection to max_trace_level, and the background on a miss.
 * Called per sample by the tile loop (render.c); allocates nothing.
 *
 * Precision: geometry and scalar intensities are double, as in POV-Ray; colours are float,
 * as POV-Ray stores them, with each operation where POV-Ray does it: a colour times a
 * scalar is a double product rounded to float, colour times colour and colour sums are
 * float operations.  Double colour arithmetic alone lands an ulp or two off POV-Ray, which
 * flips about one channel in 10^5 at a rounding boundary of the 8-bit encode; matched this
 * way the two agree (tests/render/run.sh at 1600x1200).  The colours are held in float
 * variables rather than doubles rounded through float: GCC 12's SLP vectoriser was seen to
 * drop such a rounding (the fade of tests/render/lights.scad). */
#include "render_int.h"

#include <string.h>

/* The surface point a ray has reached, with what shading needs to know about it. */
typedef struct Hit {
    double p[3];       /* world point */
    double n[3];       /* unit normal facing the ray's origin (two-sided shading, §8) */
    float pig[3];      /* pigment, linear */
    Finish f;
} Hit;

static void trace(Tracer *t, const CsgRay *r, int level, double weight, float out[3],
                  Sample *aux);

/* A colour channel times a scalar, as POV-Ray's colour-times-double: a double product
 * rounded to float. */
static inline float cmul(float c, double k)
{
    return (float)((double)c * k);
}

/* The pigment of the surface at an end: its material's colour, or the scheme's face colour;
 * the cut colour where it bounds a subtracted solid (flip), as OpenSCAD shows cut faces.
 * OpenSCAD's color() gives display (sRGB) colours, as its names and hex codes are by
 * definition: they are decoded as POV-Ray decodes `srgb`.  material(color=...) is POV-Ray's
 * linear `rgb`, used as given. */
static void pigment(const Setup *s, const CsgEnd *e, const CsgMaterial *m, float out[3])
{
    if (m && csg_material_has_color(m)) {
        for (int i = 0; i < 3; i++)
            out[i] = (float)(m->is_color ? srgb_decode(m->color[i]) : m->color[i]);
        return;
    }
    const double *src = e->flip ? s->cut : s->face;
    for (int i = 0; i < 3; i++)
        out[i] = (float)src[i];
}

/* The metallic tint of highlights: Hc = Lc (1 + m (1 - F) (P - 1)), with F POV-Ray's
 * empirical Fresnel term at the light's angle from the normal. */
static void metallic_tint(const Hit *h, double nl, const float lc[3], float hc[3])
{
    double x = fabs(acos(nl)) / M_PI_2;
    double f = RENDER_FRESNEL_A / ((x - RENDER_FRESNEL_B) * (x - RENDER_FRESNEL_B)) -
               RENDER_FRESNEL_C;
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    double k = h->f.metallic * (1.0 - f);
    for (int i = 0; i < 3; i++)
        hc[i] = lc[i] * (1.0f + cmul(h->pig[i] - 1.0f, k));
}

/* Phong and specular highlights of one light into acc.  d is the ray direction, l the unit
 * vector to the light, nl = N.L. */
static void highlights(const Hit *h, const double d[3], const double l[3], double nl,
                       const float lc[3], float acc[3])
{
    float hc[3];
    if (h->f.metallic > 0)
        metallic_tint(h, nl, lc, hc);
    else
        memcpy(hc, lc, sizeof hc);
    if (h->f.phong > 0) {
        double k = -2.0 * v3_dot(d, h->n), rd[3];
        for (int i = 0; i < 3; i++)
            rd[i] = d[i] + k * h->n[i];
        double c = v3_dot(rd, l);
        if (c > 0 && (h->f.phong_size < RENDER_PHONG_CUT_SIZE || c > RENDER_PHONG_CUT_COS)) {
            double in = h->f.phong * pow(c, h->f.phong_size);
            for (int i = 0; i < 3; i++)
                acc[i] += cmul(hc[i], in);
        }
    }
    if (h->f.specular > 0) {
        double hv[3];  /* the halfway vector between the reversed ray and the light */
        for (int i = 0; i < 3; i++)
            hv[i] = 0.5 * (-d[i] + l[i]);
        double hl = v3_len(hv);
        if (hl > 0) {
            double c = v3_dot(hv, h->n) / hl;
            if (c > 0) {
                double in = h->f.specular * pow(c, h->f.roughness_exp);
                for (int i = 0; i < 3; i++)
                    acc[i] += cmul(hc[i], in);
            }
        }
    }
}

/* The unit vector from the hit to the light and the distance; false for a light at the
 * point itself. */
static bool toward(const Light *L, const Hit *h, double l[3], double *dist)
{
    if (L->parallel) {
        memcpy(l, L->dir, 3 * sizeof *l);
        *dist = RENDER_MAX_DIST;   /* no position: nothing is behind the light */
        return true;
    }
    v3_sub(L->pos, h->p, l);
    *dist = v3_len(l);
    if (!(*dist > 0))
        return false;
    v3_scale(l, 1.0 / *dist, l);
    return true;
}

/* What light L does at h up to its shadow ray (§7): the unit vector to it, its distance,
 * its colour attenuated by fade, and N.L; false when it adds nothing (a light at the point
 * itself, a colour below the light skip, a surface facing away). */
typedef struct Lit {
    double l[3], dist, nl;
    float lc[3];
} Lit;

static bool light_pre(const Light *L, const Hit *h, Lit *o)
{
    if (!toward(L, h, o->l, &o->dist))
        return false;
    for (int i = 0; i < 3; i++)
        o->lc[i] = (float)L->color[i];
    if (!L->parallel && L->fade_power > 0 && fabs(L->fade_distance) > RENDER_FADE_EPS) {
        double a = 2.0 / (1.0 + pow(o->dist / L->fade_distance, L->fade_power));
        for (int i = 0; i < 3; i++)
            o->lc[i] = cmul(o->lc[i], a);
    }
    if (fabs((double)o->lc[0]) < RENDER_LIGHT_EPS && fabs((double)o->lc[1]) < RENDER_LIGHT_EPS &&
        fabs((double)o->lc[2]) < RENDER_LIGHT_EPS)
        return false;
    o->nl = v3_dot(h->n, o->l);
    return !(o->nl < RENDER_LIGHT_EPS);
}

/* The shadow ray from h towards the light, and its window's end. */
static double shadow_ray(const Hit *h, const Lit *o, CsgRay *sr)
{
    memcpy(sr->o, h->p, sizeof sr->o);
    memcpy(sr->d, o->l, sizeof sr->d);
    return o->dist - RENDER_SHADOW_EPS;
}

/* The light's diffuse and (unless shadowless) highlights at an unshadowed h, summed into c;
 * d is the ray direction. */
static void light_post(const Light *L, const Hit *h, const double d[3], const Lit *o, float c[3])
{
    float acc[3] = {0, 0, 0};
    if (h->f.diffuse > 0) {
        double in = h->f.brilliance != 1.0 ? pow(fabs(o->nl), h->f.brilliance) : fabs(o->nl);
        in *= h->f.diffuse;
        for (int i = 0; i < 3; i++)
            acc[i] += cmul(h->pig[i], in) * o->lc[i];
    }
    if (!L->shadowless)
        highlights(h, d, o->l, o->nl, o->lc, acc);
    for (int i = 0; i < 3; i++)
        c[i] += acc[i];
}

/* The shadow cache of light L (NULL past RENDER_SHADOW_HINTS lights): the solid that
 * blocked it last is tried first, as neighbouring pixels are mostly shadowed by the same
 * one (the answer does not depend on it). */
static uint32_t *hint_of(Tracer *t, const Light *L)
{
    size_t k = (size_t)(L - t->s->lights);
    return k < RENDER_SHADOW_HINTS ? &t->shadow_hint[k] : NULL;
}

/* One light's contribution (§7): attenuated colour, the light skip, the shadow ray, then
 * diffuse and (unless shadowless) highlights, summed into c. */
static void light_one(Tracer *t, const Light *L, const Hit *h, const double d[3], float c[3])
{
    Lit o;
    if (!light_pre(L, h, &o))
        return;
    if (!L->shadowless) {
        CsgRay sr;
        double tmax = shadow_ray(h, &o, &sr);
        t->shadow_rays++;
        if (csg_world_occluded_hint(t->s->world, &sr, RENDER_SHADOW_EPS, tmax, &t->scratch,
                                    &t->kst, hint_of(t, L))) {
            t->shadow_blocked++;
            return;
        }
    }
    light_post(L, h, d, &o, c);
}

/* Mirror reflection (§6.1) of a constant reflection k: POV-Ray blends its minimum and
 * maximum (both k) by 1 - cos_i in single precision, so the effective value is k rounded
 * twice; the reflected ray starts on the surface with no offset. */
static void reflect(Tracer *t, const CsgRay *r, const Hit *h, int level, double weight,
                    float c[3])
{
    float k = (float)h->f.reflection;
    double cos_i = -v3_dot(r->d, h->n), frac = 1.0 - cos_i;
    float kr = k;
    if (!(fabs(frac) < RENDER_LIGHT_EPS || fabs(frac - 1.0) < RENDER_LIGHT_EPS))
        kr = cmul(k, frac) + cmul(k, 1.0 - frac);
    double nd = -2.0 * v3_dot(r->d, h->n);
    CsgRay rr;
    memcpy(rr.o, h->p, sizeof rr.o);
    for (int i = 0; i < 3; i++)
        rr.d[i] = r->d[i] + nd * h->n[i];
    v3_norm_pov(rr.d, rr.d);  /* VNormalizeEq: by the reciprocal */
    t->reflected_rays++;
    float rc[3];
    trace(t, &rr, level, weight * (double)k, rc, NULL);  /* POV-Ray weighs by max(min, max) = k */
    for (int i = 0; i < 3; i++)
        c[i] += kr * rc[i];
}

/* The hit of ray r at end e, and its ambient term into c; true when lights shine on it
 * (a finish with diffuse, specular or phong). */
static bool shade_at(const Setup *s, const CsgRay *r, const CsgEnd *e, Hit *h, float c[3],
                     Sample *aux)
{
    for (int i = 0; i < 3; i++)
        h->p[i] = r->o[i] + e->t * r->d[i];
    csg_end_normal(e, h->p, h->n);
    if (v3_dot(h->n, r->d) > 0)
        v3_scale(h->n, -1.0, h->n);
    const CsgMaterial *m = csg_end_material(e);
    pigment(s, e, m, h->pig);
    finish_of(s, m, &h->f);
    if (aux) {
        aux->depth = e->t;
        memcpy(aux->normal, h->n, sizeof h->n);
        aux->id = csg_end_object(e);
    }
    float ka = (float)h->f.ambient;
    for (int i = 0; i < 3; i++)
        c[i] = h->pig[i] * ka * (float)s->ambient_light[i];
    return h->f.diffuse != 0 || h->f.specular != 0 || h->f.phong != 0;
}

static void shade(Tracer *t, const CsgRay *r, const CsgEnd *e, int level, double weight,
                  float c[3], Sample *aux)
{
    const Setup *s = t->s;
    Hit h;
    if (shade_at(s, r, e, &h, c, aux))
        for (size_t k = 0; k < s->nlights; k++)
            light_one(t, &s->lights[k], &h, r->d, c);
    if (h.f.reflection > 0)
        reflect(t, r, &h, level, weight, c);
}

/* shade for the n camera hits of a tile row (code 2 of trace's first step; the others are
 * left alone), light by light: each light's shadow rays from neighbouring hits go to the
 * kernel four at a time (csg_world_occluded_hint4).  Each pixel adds its terms in shade's
 * order (ambient, the lights in turn, then the reflection), so the colours are shade's;
 * the shadow cache sees each light's rays in pixel order, but the rays of reflections
 * come after the row's, not between its pixels (which only moves its counters). */
static void shade_row(Tracer *t, const CsgRay *r, const CsgEnd *e, const int *code, int n,
                      float (*c)[3])
{
    const Setup *s = t->s;
    Hit h[RENDER_TILE];
    bool lit[RENDER_TILE];
    for (int i = 0; i < n; i++)
        lit[i] = code[i] == 2 && shade_at(s, &r[i], &e[i], &h[i], c[i], NULL);
    CsgScratch *const sc[4] = {&t->scratch, &t->more[0], &t->more[1], &t->more[2]};
    for (size_t k = 0; k < s->nlights; k++) {
        const Light *L = &s->lights[k];
        Lit o[RENDER_TILE];
        bool on[RENDER_TILE];
        int need[RENDER_TILE], nn = 0;  /* the pixels whose shadow ray decides */
        for (int i = 0; i < n; i++) {
            on[i] = lit[i] && light_pre(L, &h[i], &o[i]);
            if (on[i] && !L->shadowless)
                need[nn++] = i;
        }
        for (int g = 0; g < nn; g += 4) {
            CsgRay sr[4];
            double tmax[4];
            bool blocked[4];
            unsigned rays = 0;
            for (int q = 0; q < 4 && g + q < nn; q++) {
                tmax[q] = shadow_ray(&h[need[g + q]], &o[need[g + q]], &sr[q]);
                rays |= 1u << q;
                t->shadow_rays++;
            }
            csg_world_occluded_hint4(s->world, sr, rays, RENDER_SHADOW_EPS, tmax, sc, &t->kst,
                                     hint_of(t, L), blocked);
            for (int q = 0; q < 4 && g + q < nn; q++)
                if (blocked[q]) {
                    on[need[g + q]] = false;
                    t->shadow_blocked++;
                }
        }
        for (int i = 0; i < n; i++)
            if (on[i])
                light_post(L, &h[i], r[i].d, &o[i], c[i]);
    }
    for (int i = 0; i < n; i++)
        if (code[i] == 2 && h[i].f.reflection > 0)
            reflect(t, &r[i], &h[i], 1, 1.0, c[i]);
}

/* The colour seen along r (unit direction) entering at trace level `level` (§9): cut off as
 * black past max_trace_level or below adc_bailout, the background on a miss. */
static void trace(Tracer *t, const CsgRay *r, int level, double weight, float out[3],
                  Sample *aux)
{
    const Setup *s = t->s;
    if (level >= s->max_level || weight < s->adc) {
        out[0] = out[1] = out[2] = 0.0f;
        return;
    }
    CsgEnd e;
    if (!csg_world_first_hit(s->world, r, RENDER_HIT_MIN, &t->scratch, &t->kst, &e) ||
        !(e.t < RENDER_MAX_DIST)) {
        for (int i = 0; i < 3; i++)
            out[i] = (float)s->background[i];
        return;
    }
    shade(t, r, &e, level + 1, weight, out, aux);
}

void trace_camera_ray(Tracer *t, const CsgRay *r, Sample *out)
{
    out->depth = (double)INFINITY;
    out->normal[0] = out->normal[1] = out->normal[2] = 0.0;
    out->id = 0;
    t->camera_rays++;
    float c[3];
    trace(t, r, 0, 1.0, c, t->s->want_aux ? out : NULL);
    for (int i = 0; i < 3; i++)
        out->rgb[i] = (double)c[i];
}

void trace_camera_rgb(Tracer *t, const CsgRay *r, float out[3])
{
    t->camera_rays++;
    trace(t, r, 0, 1.0, out, NULL);
}

/* Does trace cut a camera ray off before its first hit (max_trace_level 0, or an
 * adc_bailout above the ray's weight)?  Then the row and tile shortcuts do not apply. */
static bool cut_off(const Setup *s)
{
    return 0 >= s->max_level || 1.0 < s->adc;
}

bool trace_cone_misses(Tracer *t, const double eye[3], const double *const dirs[4], int n)
{
    const Setup *s = t->s;
    if (cut_off(s))
        return false;
    if (!csg_world_cone_misses(s->world, eye, dirs, (uint64_t)n, &t->kst))
        return false;
    t->camera_rays += (uint64_t)n;
    return true;
}

void trace_camera_row(Tracer *t, const CsgRay *r, int n, float *const *out)
{
    const Setup *s = t->s;
    if (n > RENDER_TILE || cut_off(s)) {
        for (int i = 0; i < n; i++)
            trace_camera_rgb(t, &r[i], out[i]);
        return;
    }
    CsgScratch *const sc[4] = {&t->scratch, &t->more[0], &t->more[1], &t->more[2]};
    CsgEnd e[RENDER_TILE];
    bool got[RENDER_TILE];
    int code[RENDER_TILE], i = 0;
    for (; i + 4 <= n; i += 4)
        csg_world_first_hit4(s->world, &r[i], RENDER_HIT_MIN, sc, &t->kst, &e[i], &got[i]);
    for (; i < n; i++)
        got[i] = csg_world_first_hit(s->world, &r[i], RENDER_HIT_MIN, &t->scratch, &t->kst,
                                     &e[i]);
    for (i = 0; i < n; i++) {
        t->camera_rays++;
        code[i] = got[i] && e[i].t < RENDER_MAX_DIST ? 2 : 1;
    }
    float c[RENDER_TILE][3];
    shade_row(t, r, e, code, n, c);
    for (i = 0; i < n; i++)
        for (int k = 0; k < 3; k++)
            out[i][k] = code[i] == 2 ? c[i][k] : (float)s->background[k];
}
