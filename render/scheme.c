/* scheme.c - what a scene leaves unset, and the scene resolved for tracing.  A .scad script
 * without lights looks as OpenSCAD shows it: Cornfield colours, two lights fixed to the
 * camera (OpenSCAD's preview lights) and a finish fitted to OpenSCAD's shading.  With lights,
 * unset finish terms take POV-Ray 3.7's defaults (reference §5).  Either way a surface
 * without a colour gets the scheme's face colour, or its cut colour where it bounds a
 * subtracted solid: POV-Ray's default black pigment would show nothing. */
#include "render_int.h"

#include <string.h>

/* ORDER: face, cut, background - OpenSCAD's Cornfield scheme (reference §18). */
static const unsigned char cornfield[3][3] = {
    {0xf9, 0xd7, 0x2c}, {0x9d, 0xcb, 0x51}, {0xff, 0xff, 0xe5}};

/* The sRGB decode POV-Ray applies to srgb literals (reference §4.1), in single precision as
 * POV-Ray computes it (checked with #debug): a scheme colour is then exactly what an srgb
 * literal of the same bytes gives in POV-Ray. */
double srgb_decode(double c)
{
    float x = (float)c;
    return x < 0.04045f ? (double)(x / 12.92f) : (double)powf((x + 0.055f) / 1.055f, 2.4f);
}

void render_scheme_colors(double face[3], double cut[3], double background[3])
{
    double *out[3] = {face, cut, background};
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 3; i++)
            out[k][i] = srgb_decode(cornfield[k][i] / 255.0);
}

/* OpenSCAD's preview lights are directional, at eye-space directions (-1,1,1) and (1,-1,-1):
 * together with the light skip of N.L < 0 they shade each face by |n.l|. */
size_t render_default_lights(const RenderCamera *c, CsgLight out[2])
{
    double r[3], u[3], b[3], l[3];
    camera_frame(c, r, u, b);
    for (int i = 0; i < 3; i++)
        l[i] = -r[i] + u[i] + b[i];
    v3_norm(l, l);
    for (int k = 0; k < 2; k++) {
        memset(&out[k], 0, sizeof out[k]);
        out[k].kind = CSG_LIGHT_DIRECTIONAL;
        v3_scale(l, k ? -1.0 : 1.0, out[k].position);
        out[k].color[0] = out[k].color[1] = out[k].color[2] = 1.0;
        out[k].shadowless = true;
    }
    return RENDER_DEFAULT_LIGHTS;
}

size_t render_light_count(const CsgScene *s)
{
    return s->nlights ? s->nlights : RENDER_DEFAULT_LIGHTS;
}

void render_scheme_finish(CsgMaterial *out)
{
    memset(out, 0, sizeof *out);
    out->set = CSG_MAT_AMBIENT | CSG_MAT_DIFFUSE | CSG_MAT_BRILLIANCE;
    out->color[0] = out->color[1] = out->color[2] = -1.0;
    out->color[3] = 1.0;
    out->ambient = RENDER_SCHEME_AMBIENT;
    out->diffuse = RENDER_SCHEME_DIFFUSE;
    out->brilliance = RENDER_SCHEME_BRILLIANCE;
}

/* A roughness r gives the specular exponent 1/r, stored in single precision; POV-Ray keeps
 * a zero roughness as 0 (an exponent of 0: a flat highlight). */
static double roughness_exponent(double r)
{
    return r != 0.0 ? as_float(1.0 / r) : 0.0;
}

static void pov_finish(Finish *f)
{
    f->ambient = as_float(RENDER_DEF_AMBIENT);
    f->diffuse = as_float(RENDER_DEF_DIFFUSE);
    f->brilliance = as_float(RENDER_DEF_BRILLIANCE);
    f->phong = 0.0;
    f->phong_size = as_float(RENDER_DEF_PHONG_SIZE);
    f->specular = 0.0;
    f->roughness_exp = roughness_exponent(RENDER_DEF_ROUGHNESS);
    f->metallic = 0.0;
    f->reflection = 0.0;
}

void finish_of(const Setup *s, const CsgMaterial *m, Finish *out)
{
    *out = s->finish;
    if (!m)
        return;
    unsigned k = m->set;
    if (k & CSG_MAT_AMBIENT) out->ambient = as_float(m->ambient);
    if (k & CSG_MAT_DIFFUSE) out->diffuse = as_float(m->diffuse);
    if (k & CSG_MAT_BRILLIANCE) out->brilliance = as_float(m->brilliance);
    if (k & CSG_MAT_PHONG) out->phong = as_float(m->phong);
    if (k & CSG_MAT_PHONG_SIZE) out->phong_size = as_float(m->phong_size);
    if (k & CSG_MAT_SPECULAR) out->specular = as_float(m->specular);
    if (k & CSG_MAT_ROUGHNESS) out->roughness_exp = roughness_exponent(m->roughness);
    if (k & CSG_MAT_METALLIC) out->metallic = as_float(m->metallic);
    if (k & CSG_MAT_REFLECTION) out->reflection = as_float(m->reflection);
}

static void light_of(const CsgLight *l, Light *out)
{
    memset(out, 0, sizeof *out);
    out->parallel = l->kind == CSG_LIGHT_DIRECTIONAL;
    out->shadowless = l->shadowless;
    for (int i = 0; i < 3; i++)
        out->color[i] = as_float(l->color[i]);
    if (out->parallel)
        v3_norm(l->position, out->dir);
    else
        memcpy(out->pos, l->position, sizeof out->pos);
    out->fade_distance = as_float(l->fade_distance);
    out->fade_power = as_float(l->fade_power);
}

void setup_scene(const CsgScene *s, const CsgWorld *w, const RenderCamera *c, Light *lights,
                 Setup *out)
{
    memset(out, 0, sizeof *out);
    out->world = w;
    out->cam = c;
    double bg[3];
    render_scheme_colors(out->face, out->cut, bg);
    for (int i = 0; i < 3; i++) {
        out->face[i] = as_float(out->face[i]);
        out->cut[i] = as_float(out->cut[i]);
        out->background[i] = as_float(s->has_background ? s->background[i] : bg[i]);
        out->ambient_light[i] = 1.0;
    }
    pov_finish(&out->finish);
    if (s->nlights) {
        for (size_t i = 0; i < s->nlights; i++) {
            light_of(&s->lights[i], &lights[i]);
            lights[i].at = csg_light_place(s, &s->lights[i]);
        }
        out->nlights = s->nlights;
    } else {
        CsgLight def[2];
        out->nlights = render_default_lights(c, def);
        for (size_t i = 0; i < out->nlights; i++)
            light_of(&def[i], &lights[i]);
        CsgMaterial sf;
        render_scheme_finish(&sf);
        finish_of(out, &sf, &out->finish);
    }
    out->lights = lights;
}
