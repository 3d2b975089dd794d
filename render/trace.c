/* trace.c - one ray's colour: the first hit from the kernel, POV-Ray 3.7's shading of it
 * (reference §6-§9: ambient, per light diffuse + phong + specular with metallic tint, hard
 * shadows, fade), mirror reflection to max_trace_level, and the background on a miss.
 * Called per sample by the tile loop (render.c); allocates nothing. */
#include "render_int.h"

#include <string.h>

/* The surface point a ray has reached, with what shading needs to know about it. */
typedef struct Hit {
    double p[3];       /* world point */
    double n[3];       /* unit normal facing the ray's origin (two-sided shading, §8) */
    double pig[3];     /* pigment, linear */
    Finish f;
} Hit;

static void trace(Tracer *t, const CsgRay *r, int level, double weight, double out[3],
                  Sample *aux);

/* The pigment of the surface at an end: its material's colour, or the scheme's face colour;
 * the cut colour where it bounds a subtracted solid (flip), as OpenSCAD shows cut faces. */
static void pigment(const Setup *s, const CsgEnd *e, const CsgMaterial *m, double out[3])
{
    if (m && (m->set & CSG_MAT_COLOR) && m->color[0] >= 0) {
        for (int i = 0; i < 3; i++)
            out[i] = as_float(m->color[i]);
        return;
    }
    memcpy(out, e->flip ? s->cut : s->face, 3 * sizeof *out);
}

/* The metallic tint of highlights: Hc = Lc (1 + m (1 - F) (P - 1)), with F POV-Ray's
 * empirical Fresnel term at the light's angle from the normal. */
static void metallic_tint(const Hit *h, double nl, const double lc[3], double hc[3])
{
    double x = fabs(acos(nl)) / M_PI_2;
    double f = RENDER_FRESNEL_A / ((x - RENDER_FRESNEL_B) * (x - RENDER_FRESNEL_B)) -
               RENDER_FRESNEL_C;
    f = f < 0 ? 0 : f > 1 ? 1 : f;
    double k = h->f.metallic * (1.0 - f);
    for (int i = 0; i < 3; i++)
        hc[i] = lc[i] * (1.0 + k * (h->pig[i] - 1.0));
}

/* Phong and specular highlights of one light into acc.  d is the ray direction, l the unit
 * vector to the light, nl = N.L. */
static void highlights(const Hit *h, const double d[3], const double l[3], double nl,
                       const double lc[3], double acc[3])
{
    double hc[3];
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
                acc[i] += in * hc[i];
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
                    acc[i] += in * hc[i];
            }
        }
    }
}

/* One light's contribution (§7): attenuated colour, the light skip, the shadow ray, then
 * diffuse and (unless shadowless) highlights, summed into c. */
static void light_one(Tracer *t, const Light *L, const Hit *h, const double d[3], double c[3])
{
    double l[3], dist, lc[3];
    if (L->parallel) {
        memcpy(l, L->dir, sizeof l);
        dist = RENDER_MAX_DIST;   /* no position: nothing is behind the light */
    } else {
        v3_sub(L->pos, h->p, l);
        dist = v3_len(l);
        if (!(dist > 0))
            return;
        v3_scale(l, 1.0 / dist, l);
    }
    memcpy(lc, L->color, sizeof lc);
    if (!L->parallel && L->fade_power > 0 && fabs(L->fade_distance) > RENDER_FADE_EPS) {
        double a = 2.0 / (1.0 + pow(dist / L->fade_distance, L->fade_power));
        v3_scale(lc, a, lc);
    }
    if (fabs(lc[0]) < RENDER_LIGHT_EPS && fabs(lc[1]) < RENDER_LIGHT_EPS &&
        fabs(lc[2]) < RENDER_LIGHT_EPS)
        return;
    double nl = v3_dot(h->n, l);
    if (nl < RENDER_LIGHT_EPS)
        return;
    if (!L->shadowless) {
        CsgRay sr;
        memcpy(sr.o, h->p, sizeof sr.o);
        memcpy(sr.d, l, sizeof sr.d);
        t->shadow_rays++;
        if (csg_world_occluded(t->s->world, &sr, RENDER_SHADOW_EPS, dist - RENDER_SHADOW_EPS,
                               &t->scratch, &t->kst)) {
            t->shadow_blocked++;
            return;
        }
    }
    double acc[3] = {0, 0, 0};
    if (h->f.diffuse > 0) {
        double in = h->f.brilliance != 1.0 ? pow(fabs(nl), h->f.brilliance) : fabs(nl);
        in *= h->f.diffuse;
        for (int i = 0; i < 3; i++)
            acc[i] += in * h->pig[i] * lc[i];
    }
    if (!L->shadowless)
        highlights(h, d, l, nl, lc, acc);
    for (int i = 0; i < 3; i++)
        c[i] += acc[i];
}

/* Mirror reflection (§6.1) of a constant reflection k: POV-Ray blends its minimum and
 * maximum (both k) by 1 - cos_i in single precision, so the effective value is k rounded
 * twice; the reflected ray starts on the surface with no offset. */
static void reflect(Tracer *t, const CsgRay *r, const Hit *h, int level, double weight,
                    double c[3])
{
    double k = h->f.reflection, cos_i = -v3_dot(r->d, h->n), frac = 1.0 - cos_i, kr;
    if (fabs(frac) < RENDER_LIGHT_EPS || fabs(frac - 1.0) < RENDER_LIGHT_EPS)
        kr = k;
    else
        kr = as_float(as_float(frac * k) + as_float((1.0 - frac) * k));
    double nd = -2.0 * v3_dot(r->d, h->n);
    CsgRay rr;
    memcpy(rr.o, h->p, sizeof rr.o);
    for (int i = 0; i < 3; i++)
        rr.d[i] = r->d[i] + nd * h->n[i];
    v3_norm(rr.d, rr.d);
    t->reflected_rays++;
    double rc[3];
    trace(t, &rr, level, weight * k, rc, NULL);  /* POV-Ray weighs by max(min, max) = k */
    for (int i = 0; i < 3; i++)
        c[i] += kr * rc[i];
}

static void shade(Tracer *t, const CsgRay *r, const CsgEnd *e, int level, double weight,
                  double c[3], Sample *aux)
{
    const Setup *s = t->s;
    Hit h;
    for (int i = 0; i < 3; i++)
        h.p[i] = r->o[i] + e->t * r->d[i];
    csg_end_normal(e, h.p, h.n);
    if (v3_dot(h.n, r->d) > 0)
        v3_scale(h.n, -1.0, h.n);
    const CsgMaterial *m = csg_end_material(e);
    pigment(s, e, m, h.pig);
    finish_of(s, m, &h.f);
    if (aux) {
        aux->depth = e->t;
        memcpy(aux->normal, h.n, sizeof h.n);
        aux->id = csg_end_object(e);
    }
    for (int i = 0; i < 3; i++)
        c[i] = h.pig[i] * h.f.ambient * s->ambient_light[i];
    if (h.f.diffuse != 0 || h.f.specular != 0 || h.f.phong != 0)
        for (size_t k = 0; k < s->nlights; k++)
            light_one(t, &s->lights[k], &h, r->d, c);
    if (h.f.reflection > 0)
        reflect(t, r, &h, level, weight, c);
}

/* The colour seen along r (unit direction) entering at trace level `level` (§9): cut off as
 * black past max_trace_level or below adc_bailout, the background on a miss. */
static void trace(Tracer *t, const CsgRay *r, int level, double weight, double out[3],
                  Sample *aux)
{
    const Setup *s = t->s;
    if (level >= s->max_level || weight < s->adc) {
        out[0] = out[1] = out[2] = 0.0;
        return;
    }
    CsgEnd e;
    if (!csg_world_first_hit(s->world, r, RENDER_HIT_MIN, &t->scratch, &t->kst, &e) ||
        !(e.t < RENDER_MAX_DIST)) {
        memcpy(out, s->background, 3 * sizeof *out);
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
    trace(t, r, 0, 1.0, out->rgb, t->s->want_aux ? out : NULL);
}
