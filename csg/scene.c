/* scene.c - the scene model: nodes allocated in the scene's arena, kind names, matrices.
 * lang/ fills a CsgScene; render/ and the exporters read it. */
#include "csg.h"

#include <math.h>
#include <string.h>

/* ORDER CsgKind */
static const char *const kind_names[CSG_KIND_COUNT] = {
    "group", "union", "difference", "intersection", "multmatrix", "color", "resize",
    "cube", "sphere", "cylinder", "polyhedron", "ellipsoid", "paraboloid", "hyperboloid",
    "plane", "quadric",
};

static CsgPlace place_of(const CsgScene *s, uint32_t file, uint32_t line, uint32_t col)
{
    CsgPlace pl = {NULL, line, col};
    if (s && line && file < s->nfiles)
        pl.file = s->files[file];
    return pl;
}

CsgPlace csg_node_place(const CsgScene *s, const CsgNode *n)
{
    return n ? place_of(s, n->file, n->line, n->col) : place_of(s, 0, 0, 0);
}

CsgPlace csg_light_place(const CsgScene *s, const CsgLight *l)
{
    return l ? place_of(s, l->file, l->line, l->col) : place_of(s, 0, 0, 0);
}

const char *csg_kind_name(CsgKind k)
{
    return (unsigned)k < CSG_KIND_COUNT ? kind_names[k] : "?";
}

bool csg_kind_is_solid(CsgKind k)
{
    return k >= CSG_CUBE && k < CSG_KIND_COUNT;
}

CsgScene *csg_scene_new(CsgMem *mem)
{
    CsgScene *s = csg_mem_realloc(mem, NULL, 0, sizeof *s);
    if (!s)
        return NULL;
    memset(s, 0, sizeof *s);
    csg_arena_init(&s->arena, mem);
    return s;
}

void csg_scene_free(CsgScene *s)
{
    if (!s)
        return;
    CsgMem *mem = s->arena.mem;
    csg_arena_fini(&s->arena);
    csg_mem_free(mem, s, sizeof *s);
}

CsgNode *csg_node_new(CsgScene *s, CsgKind k)
{
    CsgNode *n = csg_arena_alloc(&s->arena, sizeof *n);
    if (n) {
        n->kind = k;
        if (csg_kind_is_solid(k))
            s->primitives++;
    }
    return n;
}

void csg_mat4_identity(CsgMat4 *out)
{
    memset(out, 0, sizeof *out);
    for (int i = 0; i < 4; i++)
        out->m[i][i] = 1.0;
}

void csg_mat4_mul(const CsgMat4 *a, const CsgMat4 *b, CsgMat4 *out)
{
    CsgMat4 r;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0.0;
            for (int k = 0; k < 4; k++)
                s += a->m[i][k] * b->m[k][j];
            r.m[i][j] = s;
        }
    *out = r;
}

bool csg_mat4_moves_only(const CsgMat4 *m)
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            if (m->m[i][j] != (i == j ? 1.0 : 0.0))
                return false;
    return true;
}

static bool finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

bool csg_node_finite(const CsgNode *n)
{
    switch (n->kind) {
    case CSG_CUBE: return finite3(n->u.cube.size);
    case CSG_SPHERE: return isfinite(n->u.sphere.r);
    case CSG_ELLIPSOID: return finite3(n->u.ellipsoid.r);
    case CSG_CYLINDER:
        return isfinite(n->u.cylinder.h) && isfinite(n->u.cylinder.r1) &&
               isfinite(n->u.cylinder.r2);
    case CSG_PARABOLOID: return isfinite(n->u.paraboloid.r);
    case CSG_HYPERBOLOID:
        return isfinite(n->u.hyperboloid.r) && isfinite(n->u.hyperboloid.c) &&
               (isfinite(n->u.hyperboloid.h) || !n->u.hyperboloid.bounded);
    case CSG_PLANE: return finite3(n->u.plane.n) && isfinite(n->u.plane.d);
    case CSG_QUADRIC:
        for (int i = 0; i < 10; i++)
            if (!isfinite(n->u.quadric.coef[i]))
                return false;
        return true;
    case CSG_POLYHEDRON:
        for (size_t i = 0; i < 3 * n->u.poly.npoints; i++)
            if (!isfinite(n->u.poly.points[i]))
                return false;
        return true;
    default: return true;
    }
}
