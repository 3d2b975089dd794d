/* query.c - the language's geometry queries (qcsg extensions): inside a module, bbox(),
 * inside(p), ray_hit(o, d) and volume() measure the module's children through the geometry
 * kernel, exactly (volume: exactly where there is a closed form, else by seeded sampling). */
#include "interp.h"

#include <math.h>
#include <string.h>

enum { DEFAULT_SAMPLES = 100000 };

static Value vec3v(Lang *L, const double p[3])
{
    Value v = val_vec(L, 3);
    for (int i = 0; i < 3; i++)
        vec_push(L, v.u.v, val_num(p[i]));
    return v;
}

/* The child index argument at k: undef (all children) gives -1. */
static bool child_arg(Lang *L, const char *name, const Value *v, size_t n, size_t k,
                      double *index, Span sp)
{
    *index = -1;
    if (k >= n || v[k].type == VAL_UNDEF)
        return true;
    if (v[k].type == VAL_NUM && v[k].u.n >= 0) {
        *index = floor(v[k].u.n);
        return true;
    }
    warn(L, sp, "%s(): the child index must be a number >= 0", name);
    return false;
}

/* The world of the module's children (or of one child); NULL with a warning outside a
 * module.  The caller frees it. */
static CsgWorld *children_world(Lang *L, const char *name, Env *env, double index, Span sp)
{
    NodeList nodes = {0};
    if (!children_nodes(L, env, index, &nodes)) {
        warn(L, sp, "%s() measures the children of a module: it has no meaning outside one",
             name);
        return NULL;
    }
    CsgScene tmp;
    memset(&tmp, 0, sizeof tmp);
    tmp.roots = nodes.items;
    tmp.count = nodes.count;
    const char *err = NULL;
    CsgWorld *w = csg_world_build(&tmp, L->mem, &err);
    nodes_fini(L, &nodes);
    if (!w)
        lang_oom(L, sp);
    if (err)
        warn(L, sp, "%s(): %s", name, err);
    return w;
}

/* bbox(i): [[xmin, ymin, zmin], [xmax, ymax, zmax]]; undef when empty. */
static Value q_bbox(Lang *L, CsgWorld *w)
{
    CsgBox b = csg_world_bounds(w);
    if (!(b.lo[0] <= b.hi[0] && b.lo[1] <= b.hi[1] && b.lo[2] <= b.hi[2]))
        return val_undef();
    Value r = val_vec(L, 2);
    vec_push(L, r.u.v, vec3v(L, b.lo));
    vec_push(L, r.u.v, vec3v(L, b.hi));
    return r;
}

/* ray_hit(o, d, i): [t, point, normal] of the first surface with t > 0, or undef.  The
 * normal is the surface's outward normal (a cavity's wall faces into the cavity). */
static Value q_ray_hit(Lang *L, CsgWorld *w, const double o[3], const double d[3],
                       bool *failed)
{
    CsgRay r;
    memcpy(r.o, o, sizeof r.o);
    memcpy(r.d, d, sizeof r.d);
    CsgScratch s;
    csg_scratch_init(&s, L->mem);
    CsgEnd e;
    bool hit = csg_world_first_hit(w, &r, 0.0, &s, NULL, &e);
    *failed = s.failed;  /* out of memory: the caller frees the world, then unwinds */
    csg_scratch_fini(&s);
    if (!hit)
        return val_undef();
    double p[3], n[3];
    for (int i = 0; i < 3; i++)
        p[i] = o[i] + e.t * d[i];
    csg_end_normal(&e, p, n);
    Value v = val_vec(L, 3);
    vec_push(L, v.u.v, val_num(e.t));
    vec_push(L, v.u.v, vec3v(L, p));
    vec_push(L, v.u.v, vec3v(L, n));
    return v;
}

/* volume(i, samples, seed): [volume, standard error]; the error is 0 when exact. */
static Value q_volume(Lang *L, CsgWorld *w, const Value *v, size_t n, Span sp)
{
    double samples = DEFAULT_SAMPLES, seed = 0;
    /* checked even where the volume is exact and needs no samples: a bad argument is the
     * same mistake whatever the children are; undef takes the default */
    if (n > 1 && v[1].type != VAL_UNDEF)
        samples = v[1].type == VAL_NUM ? v[1].u.n : (double)NAN;
    if (!(samples >= 1 && samples <= 1e9)) {
        warn(L, sp, "volume(): samples must be a number from 1 to 1e9");
        return val_undef();
    }
    if (n > 2 && v[2].type != VAL_UNDEF) {
        if (v[2].type != VAL_NUM || !isfinite(v[2].u.n)) {
            warn(L, sp, "volume(): seed must be a finite number");
            return val_undef();
        }
        seed = fmod(fabs(v[2].u.n), 0x1p64);  /* the generator's seed is 64 bits */
    }
    double err, vol = csg_world_volume(w, (uint64_t)samples, (uint64_t)seed, &err);
    if (isnan(vol))
        return val_undef();  /* unbounded */
    Value r = val_vec(L, 2);
    vec_push(L, r.u.v, val_num(vol));
    vec_push(L, r.u.v, val_num(err));
    return r;
}

Value geometry_query(Lang *L, const char *name, const Value *v, size_t n, Env *env, Span sp)
{
    double index, o[3], d[3];
    bool is_inside = !strcmp(name, "inside"), is_ray = !strcmp(name, "ray_hit");
    size_t k = is_ray ? 2 : is_inside ? 1 : 0;  /* where the child index goes */
    if (is_inside && !(n >= 1 && val_to_vec3(v[0], o, false))) {
        warn(L, sp, "inside(p, i) needs a point [x, y, z]");
        return val_undef();
    }
    if (is_ray && !(n >= 2 && val_to_vec3(v[0], o, false) && val_to_vec3(v[1], d, false))) {
        warn(L, sp, "ray_hit(origin, direction, i) needs two vectors [x, y, z]");
        return val_undef();
    }
    if (is_ray && d[0] == 0 && d[1] == 0 && d[2] == 0) {
        warn(L, sp, "ray_hit(): the direction is [0, 0, 0]");
        return val_undef();
    }
    if (!child_arg(L, name, v, n, k, &index, sp))
        return val_undef();
    CsgWorld *w = children_world(L, name, env, index, sp);
    if (!w)
        return val_undef();
    bool failed = false;
    Value r = is_inside ? val_bool(csg_world_inside(w, o))
              : is_ray ? q_ray_hit(L, w, o, d, &failed)
              : !strcmp(name, "bbox") ? q_bbox(L, w)
              : q_volume(L, w, v, n, sp);
    csg_world_free(w);
    if (failed)
        lang_oom(L, sp);
    return r;
}
