/* pov_export.c - the scene as POV-Ray 3.7 SDL that renders the picture qcsg renders: the
 * resolved camera as explicit vectors, the lights the renderer uses (the default set for a
 * scene without lights), every primitive with its full texture (the renderer's colour,
 * scheme colour or cut colour, and finish), native primitives under one transform each, and
 * repeated subtrees written once with #declare.  Reads the scene model only (csg.h); the
 * mapping is documented in docs/pov.md.
 *
 * Coordinates are qcsg's, unchanged: POV-Ray's arithmetic has no handedness, so the camera's
 * `right` (the true screen-right direction) carries the frame (reference §2.4), and no sum
 * inside POV-Ray is reordered by a permutation of axes.  Numbers are written in the shortest
 * form that reads back as the same double, which POV-Ray's parser rounds correctly. */
#include "render_int.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- context --------------------------------------------------------------------------- */

/* What an object inherits from above it in the tree. */
typedef struct Ctx {
    CsgMat4 m;          /* from the object to the enclosing declaration (or the world) */
    CsgMat4 world;      /* from the object to the world: decides, as the kernel does, whether
                           a transformed solid is empty */
    CsgMaterial mat;    /* the merged material of the enclosing material() nodes */
    bool has_mat;
    bool flip;          /* under an odd number of subtractions: cut faces (scheme cut colour) */
    bool direct;        /* a direct operand of a POV-Ray intersection (or a difference's base) */
    const CsgNode *color_at;  /* the material() or color() that gave the colour, or NULL */
} Ctx;

/* A subtree used more than once, under one inherited context. */
typedef struct Decl {
    const CsgNode *node;
    uint64_t hash;
    CsgMaterial mat;
    bool has_mat, flip, direct;
    size_t count;
    int id;             /* 0 until declared */
    int8_t framed;      /* framed_solid of the node: 0 unknown, 1 no, 2 yes */
} Decl;

typedef struct Pov {
    FILE *out;          /* the objects */
    FILE *decls;        /* the #declare block, written before the objects */
    RenderDiag *d;
    const CsgScene *s;
    CsgMem *mem;
    bool mask, lights;
    double face[3], cut[3];
    Decl *tab;          /* open addressing, cap a power of two */
    size_t ntab, cap;
    struct Memo *memo;  /* node_hash and is_void of deep nodes: open addressing, by node */
    size_t nmemo, memo_cap;
    int ndecl;
    bool in_decl;       /* writing a declaration's body: no nested declarations */
    bool oom;
    unsigned warned;    /* WARN_* bits: each warning once per export */
    bool world;         /* built: its warnings name the non-finite solids but meshes */
} Pov;

/* POV-Ray 3.7's parser warns "Too many nested '{' braces" at each brace opened this deep
 * (MAX_BRACES in its parser; measured: a difference nested 197 deep, 199 braces, is read
 * quietly, 198 deep warns once). */
enum { POV_MAX_BRACES = 200 };
static int brace_depth(const char *buf, size_t n);

enum {
    WARN_ALPHA = 1, WARN_NONFINITE = 4, WARN_PAR_FADE = 8, WARN_RESIZE = 16,
    WARN_ZERO_NORMAL = 32, WARN_NONZERO = 256, WARN_FLAT = 512
};

/* ---- numbers ------------------------------------------------------------------------------ */

/* The shortest decimal that reads back as v (as_float: that rounds to the same float):
 * plain notation for ordinary magnitudes, else at most 17 significant digits with an
 * exponent. */
static bool reads_back(const char *buf, double v, bool as_float_value)
{
    double r = strtod(buf, NULL);
    return as_float_value ? (float)r == (float)v : r == v;
}

static void fmt_num(double v, bool fl, char *buf, size_t n)
{
    if (v == 0 || (fabs(v) >= 1e-4 && fabs(v) < 1e15))
        for (int k = 0; k <= 20; k++) {
            snprintf(buf, n, "%.*f", k, v);
            if (reads_back(buf, v, fl))
                return;
        }
    for (int prec = 1; prec <= 17; prec++) {
        snprintf(buf, n, "%.*g", prec, v);
        if (reads_back(buf, v, fl))
            return;
    }
}

static void num(FILE *f, double v)
{
    char buf[40];
    fmt_num(v, false, buf, sizeof buf);
    fputs(buf, f);
}

/* A value both renderers hold in single precision (colours, most finish terms): the
 * shortest decimal of the same float, when v is one. */
static void numf(FILE *f, double v)
{
    char buf[40];
    fmt_num(v, (double)(float)v == v, buf, sizeof buf);
    fputs(buf, f);
}

static void vecf(FILE *f, const double v[3])
{
    fputc('<', f);
    for (int i = 0; i < 3; i++) {
        numf(f, v[i]);
        fputs(i < 2 ? ", " : ">", f);
    }
}

static void vec3(FILE *f, double x, double y, double z)
{
    fputc('<', f);
    num(f, x);
    fputs(", ", f);
    num(f, y);
    fputs(", ", f);
    num(f, z);
    fputc('>', f);
}

static void vec(FILE *f, const double v[3])
{
    vec3(f, v[0], v[1], v[2]);
}

/* Four spaces a level, up to INDENT_MAX levels: deeper lines stay at that column, or a
 * chain nested N deep would write N^2 spaces (600 MB for 10,000 levels). */
enum { INDENT_MAX = 24 };
static void indent(FILE *f, int depth)
{
    for (int i = 0; i < depth && i < INDENT_MAX; i++)
        fputs("    ", f);
}

static bool finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* Warns "what: fmt" once per export for each kind (bit), placed at the script's place at. */
static void warn_once_at(Pov *p, unsigned bit, const char *fmt, const char *what, CsgPlace at)
{
    if (p->warned & bit)
        return;
    p->warned |= bit;
    rdiag_warn_at(p->d, at, "%s: %s", what, fmt);
}

/* warn_once_at, placed at node at (NULL: nowhere). */
static void warn_once(Pov *p, unsigned bit, const char *fmt, const char *what,
                      const CsgNode *at)
{
    warn_once_at(p, bit, fmt, what, csg_node_place(p->s, at));
}

/* ---- matrices ----------------------------------------------------------------------------- */

/* Singular as the kernel decides when it inverts a solid's matrix: such a solid is empty. */
static bool singular(const CsgMat4 *m)
{
    const double (*a)[4] = m->m;
    double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    double c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    double c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    return !(fabs(det) > 0) || !isfinite(det);
}

/* One transform item for m (column vectors, p' = M p): nothing for the identity, `translate`
 * for a pure translation (POV-Ray then moves spheres and boxes exactly, without a matrix),
 * else one `matrix` with the images of the axes, then the translation (reference §3). */
static void transform(FILE *f, const CsgMat4 *m)
{
    const double (*a)[4] = m->m;
    if (csg_mat4_moves_only(m)) {
        if (a[0][3] != 0 || a[1][3] != 0 || a[2][3] != 0) {
            fputs(" translate ", f);
            vec3(f, a[0][3], a[1][3], a[2][3]);
        }
        return;
    }
    fputs(" matrix <", f);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 3; i++) {
            num(f, a[i][j]);
            if (i < 2 || j < 3)
                fputs(j < 3 && i == 2 ? ",  " : ", ", f);
        }
    fputc('>', f);
}

/* ---- which subtrees the kernel keeps ---------------------------------------------------- */

/* The local checks of csg/prim.c: a non-positive size or radius makes an empty solid. */
static bool solid_valid(const CsgNode *n)
{
    switch (n->kind) {
    case CSG_CUBE:
        return n->u.cube.size[0] > 0 && n->u.cube.size[1] > 0 && n->u.cube.size[2] > 0;
    case CSG_SPHERE:
        return n->u.sphere.r > 0;
    case CSG_ELLIPSOID:
        return n->u.ellipsoid.r[0] > 0 && n->u.ellipsoid.r[1] > 0 && n->u.ellipsoid.r[2] > 0;
    case CSG_CYLINDER: {
        double h = n->u.cylinder.h, r1 = n->u.cylinder.r1, r2 = n->u.cylinder.r2;
        return h > 0 && r1 >= 0 && r2 >= 0 && !(r1 == 0 && r2 == 0);
    }
    case CSG_PARABOLOID:
        return n->u.paraboloid.r > 0 && n->u.paraboloid.h > 0 && isfinite(n->u.paraboloid.h);
    case CSG_HYPERBOLOID: {
        double h = n->u.hyperboloid.h;
        if (!(n->u.hyperboloid.r > 0) || !(n->u.hyperboloid.c > 0))
            return false;
        return !(n->u.hyperboloid.bounded && isfinite(h)) || h > 0;
    }
    default:
        return true;
    }
}

static bool resize_scale(Pov *p, const CsgNode *n, CsgMat4 *out);

/* node_hash and is_void cost the size of the subtree they are asked about, and both are
 * asked of every node on the way down, so a chain of N nested operations took N^2 / 2 steps
 * (a 10,000-deep difference took 110 s).  Nodes at least MEMO_DEPTH deep keep their answers
 * here, so each is computed once; shallower subtrees are cheap to redo, and a wide, flat
 * scene of millions of solids needs no entries at all. */
enum { MEMO_DEPTH = 32 };
typedef struct Memo {
    const CsgNode *n;
    uint64_t hash;
    bool has_hash;
    int8_t is_void;      /* -1 not known, else is_void(n, w) */
    CsgMat4 w;
} Memo;

/* n's entry, added empty when missing; NULL for a shallow node or when out of memory (the
 * caller then computes the answer itself). */
static Memo *memo_of(Pov *p, const CsgNode *n)
{
    if (n->depth < MEMO_DEPTH)
        return NULL;
    if (2 * (p->nmemo + 1) > p->memo_cap) {
        size_t ncap = p->memo_cap ? 2 * p->memo_cap : 256;
        Memo *t = csg_mem_realloc(p->mem, NULL, 0, ncap * sizeof *t);
        if (!t)
            return NULL;
        memset(t, 0, ncap * sizeof *t);
        for (size_t i = 0; i < p->memo_cap; i++) {
            if (!p->memo[i].n)
                continue;
            size_t j = ((uintptr_t)p->memo[i].n >> 4) & (ncap - 1);
            while (t[j].n)
                j = (j + 1) & (ncap - 1);
            t[j] = p->memo[i];
        }
        csg_mem_free(p->mem, p->memo, p->memo_cap * sizeof *p->memo);
        p->memo = t;
        p->memo_cap = ncap;
    }
    size_t j = ((uintptr_t)n >> 4) & (p->memo_cap - 1);
    for (; p->memo[j].n; j = (j + 1) & (p->memo_cap - 1))
        if (p->memo[j].n == n)
            return &p->memo[j];
    Memo *e = &p->memo[j];
    e->n = n;
    e->has_hash = false;
    e->is_void = -1;
    p->nmemo++;
    return e;
}

static bool is_void_of(Pov *p, const CsgNode *n, const CsgMat4 *w);

/* True when the kernel builds nothing for n under the world matrix w (csg/world.c): empty
 * solids are dropped, a difference needs its first child, an intersection all of them. */
static bool is_void(Pov *p, const CsgNode *n, const CsgMat4 *w)
{
    Memo *e = memo_of(p, n);
    if (e && e->is_void >= 0 && !memcmp(&e->w, w, sizeof *w))
        return e->is_void;
    bool v = is_void_of(p, n, w);
    if ((e = memo_of(p, n)) != NULL) {  /* again: the table may have grown meanwhile */
        e->is_void = v;
        e->w = *w;
    }
    return v;
}

static bool is_void_of(Pov *p, const CsgNode *n, const CsgMat4 *w)
{
    if (n->flags & CSG_FLAG_BACKGROUND)
        return true;
    if (csg_kind_is_solid(n->kind))
        return !solid_valid(n) || singular(w);
    CsgMat4 mm = *w;
    if (n->kind == CSG_TRANSFORM) {
        csg_mat4_mul(w, n->u.matrix, &mm);
    } else if (n->kind == CSG_RESIZE) {
        CsgMat4 sm;
        resize_scale(p, n, &sm);
        csg_mat4_mul(w, &sm, &mm);
    }
    if (n->kind == CSG_DIFFERENCE)
        return n->count == 0 || is_void(p, n->children[0], &mm);
    if (n->kind == CSG_INTERSECTION) {
        for (size_t i = 0; i < n->count; i++)
            if (is_void(p, n->children[i], &mm))
                return true;
        return n->count == 0;
    }
    for (size_t i = 0; i < n->count; i++)
        if (!is_void(p, n->children[i], &mm))
            return false;
    return true;
}

/* resize(): the kernel scales the children's bounds, built under the identity, to the new
 * size (csg/world.c build_resize); the bounds come from the kernel itself. */
static bool resize_scale(Pov *p, const CsgNode *n, CsgMat4 *out)
{
    csg_mat4_identity(out);
    CsgScene *tmp = csg_scene_new(p->mem);
    if (!tmp) {
        p->oom = true;
        return false;
    }
    tmp->count = n->count;
    tmp->roots = n->children;
    const char *err = NULL;
    CsgWorld *w = csg_world_build(tmp, p->mem, &err);
    tmp->roots = NULL;
    tmp->count = 0;
    csg_scene_free(tmp);
    if (!w || err) {
        if (!w)
            p->oom = true;
        else
            warn_once(p, WARN_RESIZE, "its children cannot be measured by the kernel; "
                      "exported unscaled", "resize()", n);
        csg_world_free(w);
        return false;
    }
    CsgBox box = csg_world_bounds(w);
    csg_world_free(w);
    double s[3];
    csg_resize_scale(n, &box, s);  /* exactly the kernel's scale */
    for (int i = 0; i < 3; i++)
        out->m[i][i] = s[i];
    return true;
}

/* ---- materials --------------------------------------------------------------------------- */

/* The inner material's terms win, term by term (as csg/world.c merge_material). */
static void merge(CsgMaterial *m, bool *has, const CsgMaterial *inner)
{
    if (!*has) {
        *m = *inner;
        *has = true;
        return;
    }
    CsgMaterial out = *m;
    if (csg_material_has_color(inner)) {
        memcpy(out.color, inner->color, sizeof out.color);
        out.is_color = inner->is_color;
    }
    double *dst[] = {NULL, &out.ambient, &out.diffuse, &out.brilliance, &out.phong,
                     &out.phong_size, &out.specular, &out.roughness, &out.metallic,
                     &out.reflection};
    const double *src[] = {NULL, &inner->ambient, &inner->diffuse, &inner->brilliance,
                           &inner->phong, &inner->phong_size, &inner->specular,
                           &inner->roughness, &inner->metallic, &inner->reflection};
    for (int k = 1; k < 10; k++)
        if (inner->set & (1u << k))
            *dst[k] = *src[k];
    out.set |= inner->set;
    *m = out;
}

static bool mat_equal(const CsgMaterial *a, bool ha, const CsgMaterial *b, bool hb)
{
    if (ha != hb)
        return false;
    if (!ha)
        return true;
    if (a->set != b->set || memcmp(a->color, b->color, sizeof a->color) != 0 ||
        a->is_color != b->is_color)
        return false;
    const double va[] = {a->ambient, a->diffuse, a->brilliance, a->phong, a->phong_size,
                         a->specular, a->roughness, a->metallic, a->reflection};
    const double vb[] = {b->ambient, b->diffuse, b->brilliance, b->phong, b->phong_size,
                         b->specular, b->roughness, b->metallic, b->reflection};
    return memcmp(va, vb, sizeof va) == 0;
}

/* The finish terms, ORDER CSG_MAT_AMBIENT .. CSG_MAT_REFLECTION, with POV-Ray's defaults. */
static const char *const finish_names[] = {"ambient", "diffuse", "brilliance", "phong",
                                           "phong_size", "specular", "roughness", "metallic",
                                           "reflection"};
static const double pov_defaults[] = {RENDER_DEF_AMBIENT, RENDER_DEF_DIFFUSE,
                                      RENDER_DEF_BRILLIANCE, 0.0, RENDER_DEF_PHONG_SIZE, 0.0,
                                      RENDER_DEF_ROUGHNESS, 0.0, 0.0};

/* pigment and finish of a primitive: the renderer's pigment() and finish_of() as SDL. */
static void texture(Pov *p, const Ctx *c, const CsgNode *at)
{
    FILE *f = p->out;
    if (p->mask)
        return;  /* the #default texture: flat white */
    const CsgMaterial *m = c->has_mat ? &c->mat : NULL;
    if (m && csg_material_has_color(m)) {
        if (m->color[3] < 1)
            warn_once(p, WARN_ALPHA, "qcsg renders every solid opaque; exported opaque",
                      "alpha below 1", c->color_at ? c->color_at : at);
        /* color() is display sRGB, decoded as POV-Ray decodes srgb; material(color=) is
           linear, POV-Ray's rgb */
        fputs(m->is_color ? " pigment { srgb " : " pigment { rgb ", f);
        if (m->is_color)
            vec(f, m->color);   /* decoded from this value: exactly it */
        else
            vecf(f, m->color);
    } else {
        fputs(" pigment { rgb ", f);
        vecf(f, c->flip ? p->cut : p->face);
    }
    fputs(" }", f);
    CsgMaterial scheme;
    render_scheme_finish(&scheme);
    const double sv[] = {scheme.ambient, scheme.diffuse, scheme.brilliance};
    const double mv[] = {m ? m->ambient : 0, m ? m->diffuse : 0, m ? m->brilliance : 0,
                         m ? m->phong : 0, m ? m->phong_size : 0, m ? m->specular : 0,
                         m ? m->roughness : 0, m ? m->metallic : 0, m ? m->reflection : 0};
    bool open = false;
    for (int k = 0; k < 9; k++) {
        unsigned bit = CSG_MAT_AMBIENT << k;
        double v = pov_defaults[k];
        bool give = false;
        if (m && (m->set & bit)) {
            v = mv[k];
            give = true;
        } else if (!p->lights && k < 3) {
            v = sv[k];   /* OpenSCAD's look for a scene without lights (scheme.c) */
            give = true;
        }
        if (!give)
            continue;
        fputs(open ? " " : " finish { ", f);
        open = true;
        fprintf(f, "%s ", finish_names[k]);
        if (bit == CSG_MAT_ROUGHNESS)
            num(f, v);   /* POV-Ray and the renderer take 1/roughness in double first */
        else
            numf(f, v);
    }
    if (open)
        fputs(" }", f);
}

/* ---- primitives --------------------------------------------------------------------------- */

/* quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }.  As a direct operand of an intersection it is
 * written negated with `inverse` (the same coefficients after POV-Ray's inversion): POV-Ray
 * 3.7 computes wrong bounds for a plain quadric there (reference §13.1-2), not for an
 * inverted one. */
static void quadric(Pov *p, const double q[10], const Ctx *c, const CsgNode *at,
                    int depth)
{
    FILE *f = p->out;
    double s = c->direct ? -1.0 : 1.0;
    indent(f, depth);
    fputs("quadric { ", f);
    vec3(f, s * q[0], s * q[1], s * q[2]);
    fputs(", ", f);
    vec3(f, s * q[3], s * q[4], s * q[5]);
    fputs(", ", f);
    vec3(f, s * q[6], s * q[7], s * q[8]);
    fputs(", ", f);
    num(f, s * q[9]);
    if (c->direct)
        fputs(" inverse", f);
    texture(p, c, at);
    transform(f, &c->m);
    fputs(" }\n", f);
}

/* A quadric clipped by planes (a bounded paraboloid or hyperboloid), as the kernel holds it:
 * intersection { quadric, plane... } with the texture on each part. */
static void clipped_quadric(Pov *p, const double q[10], double planes[][4], int np,
                            const Ctx *c, const CsgNode *at, int depth)
{
    FILE *f = p->out;
    Ctx in = *c;
    csg_mat4_identity(&in.m);
    in.direct = true;
    indent(f, depth);
    fputs("intersection {\n", f);
    quadric(p, q, &in, at, depth + 1);
    for (int k = 0; k < np; k++) {
        indent(f, depth + 1);
        fputs("plane { ", f);
        vec3(f, planes[k][0], planes[k][1], planes[k][2]);
        fputs(", ", f);
        num(f, planes[k][3]);
        texture(p, c, at);
        fputs(" }\n", f);
    }
    if (!csg_mat4_moves_only(&c->m) || c->m.m[0][3] != 0 || c->m.m[1][3] != 0 || c->m.m[2][3] != 0) {
        indent(f, depth + 1);
        transform(f, &c->m);
        fputc('\n', f);
    }
    indent(f, depth);
    fputs("}\n", f);
}

static void paraboloid(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    double r = n->u.paraboloid.r, h = n->u.paraboloid.h;
    /* x^2 + y^2 - (r^2/h) z <= 0 (csg/prim.c local_paraboloid) */
    double q[10] = {1, 1, 0, 0, 0, 0, 0, 0, -r * r / h / 2 * 2, 0};
    if (!n->u.paraboloid.bounded) {
        quadric(p, q, c, n, depth);
        return;
    }
    double cap[1][4] = {{0, 0, 1, h}};
    clipped_quadric(p, q, cap, 1, c, n, depth);
}

static void hyperboloid(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    double r = n->u.hyperboloid.r, cc = n->u.hyperboloid.c, h = n->u.hyperboloid.h;
    bool two = n->u.hyperboloid.sheets == 2;
    double zc = n->u.hyperboloid.center || !isfinite(h) ? 0.0 : h / 2;
    /* csg/prim.c local_hyperboloid, its symmetric matrix as full coefficients */
    double q[10] = {1 / (r * r), 1 / (r * r), -1 / (cc * cc), 0, 0, 0, 0, 0,
                    zc / (cc * cc) * 2, -zc * zc / (cc * cc) + (two ? 1.0 : -1.0)};
    if (!(n->u.hyperboloid.bounded && isfinite(h))) {
        quadric(p, q, c, n, depth);
        return;
    }
    double slab[2][4] = {{0, 0, -1, -(zc - h / 2)}, {0, 0, 1, zc + h / 2}};
    clipped_quadric(p, q, slab, 2, c, n, depth);
}

static void plane(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    FILE *f = p->out;
    const double *v = n->u.plane.n;
    double len = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(len > 0)) {
        warn_once(p, WARN_ZERO_NORMAL, "has no direction; left out", "plane() normal",
                  n);
        return;
    }
    /* the kernel divides (n, -d) by |n|; POV-Ray normalises n but not d */
    indent(f, depth);
    fputs("plane { ", f);
    vec(f, v);
    fputs(", ", f);
    num(f, n->u.plane.d / len);
    texture(p, c, n);
    transform(f, &c->m);
    fputs(" }\n", f);
}

static void cylinder(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    FILE *f = p->out;
    double h = n->u.cylinder.h, r1 = n->u.cylinder.r1, r2 = n->u.cylinder.r2;
    double z0 = n->u.cylinder.center ? -h / 2 : 0.0, z1 = z0 + h;
    indent(f, depth);
    if (r1 == r2) {
        fputs("cylinder { ", f);
        vec3(f, 0, 0, z0);
        fputs(", ", f);
        vec3(f, 0, 0, z1);
        fputs(", ", f);
        num(f, r1);
    } else {
        fputs("cone { ", f);
        vec3(f, 0, 0, z0);
        fputs(", ", f);
        num(f, r1);
        fputs(", ", f);
        vec3(f, 0, 0, z1);
        fputs(", ", f);
        num(f, r2);
    }
    if (n->u.cylinder.open)
        fputs(" open", f);
    texture(p, c, n);
    transform(f, &c->m);
    fputs(" }\n", f);
}

/* ---- polyhedra ------------------------------------------------------------------------- */

/* `name { count, <v>, ... }` over count vectors of 3 doubles, four to a line. */
static void vector_list(FILE *f, int depth, const char *name, const double *v, size_t count)
{
    indent(f, depth + 1);
    fprintf(f, "%s { %zu", name, count);
    for (size_t k = 0; k < count; k++) {
        fputs(k % 4 ? ", " : ",\n", f);
        if (k % 4 == 0)
            indent(f, depth + 2);
        /* a point that is not finite is in no exported triangle (csg_mesh_triangles): a
           zero keeps the indices and POV-Ray's parser content */
        const double *q = v + 3 * k, zero[3] = {0, 0, 0};
        vec(f, isfinite(q[0]) && isfinite(q[1]) && isfinite(q[2]) ? q : zero);
    }
    fputs(" }\n", f);
}

/* `name { count, <a, b, c>, ... }`, six to a line: the triples v, or (corners) <3t, 3t+1,
 * 3t+2> for per-corner normals. */
static void index_list(FILE *f, int depth, const char *name, uint32_t (*v)[3],
                       size_t count, bool corners)
{
    indent(f, depth + 1);
    fprintf(f, "%s { %zu", name, count);
    for (size_t t = 0; t < count; t++) {
        fputs(t % 6 ? ", " : ",\n", f);
        if (t % 6 == 0)
            indent(f, depth + 2);
        if (corners)
            fprintf(f, "<%zu, %zu, %zu>", 3 * t, 3 * t + 1, 3 * t + 2);
        else
            fprintf(f, "<%u, %u, %u>", v[t][0], v[t][1], v[t][2]);
    }
    fputs(" }\n", f);
}

/* A multi-line object's texture, transform and closing brace. */
static void object_end(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    texture(p, c, n);
    transform(p->out, &c->m);
    fputc('\n', p->out);
    indent(p->out, depth);
    fputs("}\n", p->out);
}

/* polygon3d as POV-Ray's polygon: each loop written out and closed by repeating its first
 * point, split where it returns to it (csg_polygon_pov_loops, which the renderer's test of
 * the polygon shares).  POV-Ray fills by the even-odd rule, as polygon3d does by default. */
static void polygon_surface(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    FILE *f = p->out;
    size_t nidx = n->u.poly.nfaces ? n->u.poly.face_start[n->u.poly.nfaces] : 0;
    uint32_t *ix = csg_mem_realloc(p->mem, NULL, 0, (2 * nidx + 1) * sizeof *ix);
    if (!ix) {
        p->oom = true;
        return;
    }
    size_t total = csg_polygon_pov_loops(n, ix);
    if (total == 0) {
        csg_mem_free(p->mem, ix, (2 * nidx + 1) * sizeof *ix);
        return;
    }
    if (n->u.poly.rule == CSG_RULE_NONZERO)
        warn_once(p, WARN_NONZERO, "POV-Ray's polygon fills by the even-odd rule; exported so "
                  "(the same unless loops overlap or cross themselves)", "polygon3d()", n);
    bool flat_off = false;
    if (!csg_polygon_pov_degenerate(n, p->mem, &flat_off))
        p->oom = true;
    if (flat_off)
        warn_once(p, WARN_FLAT, "its points are not in one plane within 1e-10, so POV-Ray "
                  "draws nothing of it; qcsg draws it on their mean plane", "polygon3d()", n);
    indent(f, depth);
    fprintf(f, "polygon { %zu", total);
    for (size_t k = 0, first = 0; k < total; k++) {
        bool start = k == first;  /* each part on a line of its own */
        fputs(start ? ",\n" : ", ", f);
        if (start)
            indent(f, depth + 1);
        vec(f, n->u.poly.points + 3 * (size_t)ix[k]);
        if (k > first && ix[k] == ix[first])
            first = k + 1;  /* its closing point: the next part starts after it */
    }
    csg_mem_free(p->mem, ix, (2 * nidx + 1) * sizeof *ix);
    fputc('\n', f);
    indent(f, depth + 1);
    object_end(p, n, c, depth);
}

/* mesh2 from the kernel's own triangles and smooth normals (csg_mesh_triangles), so POV-Ray
 * draws exactly what qcsg traces; with inside_vector when the faces close a solid (an open
 * mesh is a surface in qcsg and in POV-Ray alike). */
static void polyhedron(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    if (n->u.poly.polygon) {
        polygon_surface(p, n, c, depth);
        return;
    }
    FILE *f = p->out;
    int topo = n->u.poly.topology;
    uint32_t edge[2];
    CsgMeshTris mt;
    if ((topo == CSG_TOPO_UNKNOWN && (topo = csg_mesh_check(n, p->mem, edge)) < 0) ||
        csg_mesh_triangles(n, p->mem, &mt)) {
        p->oom = true;
        return;
    }
    if (mt.count == 0) {
        csg_mesh_triangles_free(&mt);
        return;
    }
    size_t dropped = mt.dropped;
    indent(f, depth);
    fprintf(f, "mesh2 {\n");
    vector_list(f, depth, "vertex_vectors", n->u.poly.points, n->u.poly.npoints);
    if (mt.normals)  /* smooth triangles: one normal per corner, in the mesh's own space */
        vector_list(f, depth, "normal_vectors", mt.normals[0][0], 3 * mt.count);
    index_list(f, depth, "face_indices", mt.v, mt.count, false);
    if (mt.normals)
        index_list(f, depth, "normal_indices", NULL, mt.count, true);
    csg_mesh_triangles_free(&mt);
    indent(f, depth + 1);
    if (topo == CSG_TOPO_CLOSED && !dropped)  /* with a hole, a surface, as qcsg has it */
        fputs("inside_vector <0, 0, 1>", f);
    object_end(p, n, c, depth);
}

static void solid(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    FILE *f = p->out;
    if (n->kind == CSG_POLYHEDRON && !n->u.poly.polygon && !csg_node_finite(n)) {
        if (!p->world)  /* the world warns of it, as of the others */
            warn_once(p, WARN_NONFINITE, "has a point that is not a finite number; the "
                      "triangles at it are left out", csg_kind_name(n->kind), n);
    } else if (!csg_node_finite(n)) {
        if (!p->world)
            warn_once(p, WARN_NONFINITE, "has a parameter that is not a finite number; left out",
                      n->kind == CSG_POLYHEDRON ? "polygon3d" : csg_kind_name(n->kind), n);
        return;
    }
    Ctx e = *c;
    switch (n->kind) {
    case CSG_CUBE: {
        double lo[3], hi[3];
        for (int i = 0; i < 3; i++) {
            lo[i] = n->u.cube.center ? -n->u.cube.size[i] / 2 : 0.0;
            hi[i] = lo[i] + n->u.cube.size[i];
        }
        indent(f, depth);
        fputs("box { ", f);
        vec(f, lo);
        fputs(", ", f);
        vec(f, hi);
        break;
    }
    case CSG_ELLIPSOID: {
        const double *r = n->u.ellipsoid.r;
        indent(f, depth);
        fputs("sphere { <0, 0, 0>, ", f);
        if (r[0] == r[1] && r[1] == r[2]) {
            num(f, r[0]);
            break;
        }
        fputs("1", f);  /* the semi-axes folded into the one matrix */
        CsgMat4 sc;
        csg_mat4_identity(&sc);
        for (int i = 0; i < 3; i++)
            sc.m[i][i] = r[i];
        csg_mat4_mul(&c->m, &sc, &e.m);
        break;
    }
    case CSG_SPHERE:
        indent(f, depth);
        fputs("sphere { <0, 0, 0>, ", f);
        num(f, n->u.sphere.r);
        break;
    case CSG_CYLINDER: cylinder(p, n, c, depth); return;
    case CSG_PARABOLOID: paraboloid(p, n, c, depth); return;
    case CSG_HYPERBOLOID: hyperboloid(p, n, c, depth); return;
    case CSG_PLANE: plane(p, n, c, depth); return;
    case CSG_QUADRIC: quadric(p, n->u.quadric.coef, c, n, depth); return;
    case CSG_POLYHEDRON: polyhedron(p, n, c, depth); return;
    default: return;
    }
    texture(p, &e, n);
    transform(f, &e.m);
    fputs(" }\n", f);
}

/* ---- repeated subtrees -------------------------------------------------------------------- */

static uint64_t mix(uint64_t h, const void *data, size_t n)
{
    const unsigned char *b = data;
    for (size_t i = 0; i < n; i++)
        h = (h ^ b[i]) * 1099511628211ull;
    return h;
}

static uint64_t mix_d(uint64_t h, double v)
{
    return mix(h, &v, sizeof v);
}

/* The parameters of a node as doubles (and their count): what makes two nodes of a kind
 * the same.  Pointed-to data (matrices, coefficients, meshes) is hashed and compared apart. */
static int node_params(const CsgNode *n, double out[20])
{
    switch (n->kind) {
    case CSG_CUBE:
        memcpy(out, n->u.cube.size, 3 * sizeof *out);
        out[3] = n->u.cube.center;
        return 4;
    case CSG_SPHERE: out[0] = n->u.sphere.r; return 1;
    case CSG_ELLIPSOID: memcpy(out, n->u.ellipsoid.r, 3 * sizeof *out); return 3;
    case CSG_CYLINDER:
        out[0] = n->u.cylinder.h, out[1] = n->u.cylinder.r1, out[2] = n->u.cylinder.r2;
        out[3] = n->u.cylinder.center, out[4] = n->u.cylinder.open;
        return 5;
    case CSG_PARABOLOID:
        out[0] = n->u.paraboloid.r, out[1] = n->u.paraboloid.h;
        out[2] = n->u.paraboloid.bounded;
        return 3;
    case CSG_HYPERBOLOID:
        out[0] = n->u.hyperboloid.r, out[1] = n->u.hyperboloid.c, out[2] = n->u.hyperboloid.h;
        out[3] = n->u.hyperboloid.sheets, out[4] = n->u.hyperboloid.center;
        out[5] = n->u.hyperboloid.bounded;
        return 6;
    case CSG_PLANE: memcpy(out, n->u.plane.n, 3 * sizeof *out); out[3] = n->u.plane.d; return 4;
    case CSG_QUADRIC: memcpy(out, n->u.quadric.coef, 10 * sizeof *out); return 10;
    case CSG_TRANSFORM: memcpy(out, n->u.matrix->m, 12 * sizeof *out); return 12;
    case CSG_RESIZE:
        memcpy(out, n->u.resize.size, 3 * sizeof *out);
        memcpy(out + 3, n->u.resize.autosz, 3 * sizeof *out);
        return 6;
    case CSG_MATERIAL: {
        const CsgMaterial *m = n->u.material;
        const double v[] = {m->set, m->is_color, m->color[0], m->color[1], m->color[2],
                            m->color[3], m->ambient, m->diffuse, m->brilliance, m->phong,
                            m->phong_size, m->specular, m->roughness, m->metallic,
                            m->reflection};
        memcpy(out, v, sizeof v);
        return (int)(sizeof v / sizeof v[0]);
    }
    default: return 0;
    }
}

static uint64_t node_hash_of(Pov *p, const CsgNode *n);

static uint64_t node_hash(Pov *p, const CsgNode *n)
{
    Memo *e = memo_of(p, n);
    if (e && e->has_hash)
        return e->hash;
    uint64_t h = node_hash_of(p, n);
    if ((e = memo_of(p, n)) != NULL) {
        e->hash = h;
        e->has_hash = true;
    }
    return h;
}

static uint64_t node_hash_of(Pov *p, const CsgNode *n)
{
    uint64_t h = 1469598103934665603ull;
    int kind = n->kind;
    unsigned bg = n->flags & CSG_FLAG_BACKGROUND;
    h = mix(h, &kind, sizeof kind);
    h = mix(h, &bg, sizeof bg);
    double v[20];
    int np = node_params(n, v);
    for (int i = 0; i < np; i++)
        h = mix_d(h, v[i]);
    if (n->kind == CSG_POLYHEDRON) {
        h = mix(h, n->u.poly.points, 3 * n->u.poly.npoints * sizeof *n->u.poly.points);
        h = mix(h, n->u.poly.indices,
                n->u.poly.face_start[n->u.poly.nfaces] * sizeof *n->u.poly.indices);
    }
    h = mix(h, &n->count, sizeof n->count);
    for (size_t i = 0; i < n->count; i++) {
        uint64_t c = node_hash(p, n->children[i]);
        h = mix(h, &c, sizeof c);
    }
    return h;
}

static bool node_equal(const CsgNode *a, const CsgNode *b)
{
    if (a == b)
        return true;
    if (a->kind != b->kind || a->count != b->count ||
        (a->flags & CSG_FLAG_BACKGROUND) != (b->flags & CSG_FLAG_BACKGROUND))
        return false;
    double va[20], vb[20];
    int na = node_params(a, va);
    node_params(b, vb);
    if (memcmp(va, vb, (size_t)na * sizeof *va) != 0)
        return false;
    if (a->kind == CSG_POLYHEDRON) {
        size_t ni = a->u.poly.face_start[a->u.poly.nfaces];
        if (a->u.poly.npoints != b->u.poly.npoints || a->u.poly.nfaces != b->u.poly.nfaces ||
            memcmp(a->u.poly.points, b->u.poly.points,
                   3 * a->u.poly.npoints * sizeof *a->u.poly.points) != 0 ||
            memcmp(a->u.poly.face_start, b->u.poly.face_start,
                   (a->u.poly.nfaces + 1) * sizeof *a->u.poly.face_start) != 0 ||
            memcmp(a->u.poly.indices, b->u.poly.indices, ni * sizeof *a->u.poly.indices))
            return false;
    }
    for (size_t i = 0; i < a->count; i++)
        if (!node_equal(a->children[i], b->children[i]))
            return false;
    return true;
}

static uint64_t ctx_hash(uint64_t h, const Ctx *c)
{
    h = mix(h, &c->flip, sizeof c->flip);
    h = mix(h, &c->direct, sizeof c->direct);
    if (c->has_mat) {
        double v[20];
        CsgNode fake;
        memset(&fake, 0, sizeof fake);
        fake.kind = CSG_MATERIAL;
        fake.u.material = &c->mat;
        int np = node_params(&fake, v);
        for (int i = 0; i < np; i++)
            h = mix_d(h, v[i]);
    }
    return h;
}

/* The entry for (n, c): found, or added with count 0; NULL when out of memory. */
static Decl *decl_find(Pov *p, const CsgNode *n, const Ctx *c)
{
    if (2 * (p->ntab + 1) > p->cap) {
        size_t ncap = p->cap ? 2 * p->cap : 64;
        Decl *t = csg_mem_realloc(p->mem, NULL, 0, ncap * sizeof *t);
        if (!t) {
            p->oom = true;
            return NULL;
        }
        memset(t, 0, ncap * sizeof *t);
        for (size_t i = 0; i < p->cap; i++) {
            if (!p->tab[i].node)
                continue;
            size_t j = p->tab[i].hash & (ncap - 1);
            while (t[j].node)
                j = (j + 1) & (ncap - 1);
            t[j] = p->tab[i];
        }
        csg_mem_free(p->mem, p->tab, p->cap * sizeof *p->tab);
        p->tab = t;
        p->cap = ncap;
    }
    uint64_t h = ctx_hash(node_hash(p, n), c);
    size_t j = h & (p->cap - 1);
    for (; p->tab[j].node; j = (j + 1) & (p->cap - 1)) {
        Decl *e = &p->tab[j];
        if (e->hash == h && e->flip == c->flip && e->direct == c->direct &&
            mat_equal(&e->mat, e->has_mat, &c->mat, c->has_mat) && node_equal(e->node, n))
            return e;
    }
    Decl *e = &p->tab[j];
    memset(e, 0, sizeof *e);
    e->node = n;
    e->hash = h;
    e->mat = c->mat;
    e->has_mat = c->has_mat;
    e->flip = c->flip;
    e->direct = c->direct;
    p->ntab++;
    return e;
}

/* ---- the tree ------------------------------------------------------------------------------ */

/* The context of n's children (after n's own transform, material or resize). */
static void child_ctx(Pov *p, const CsgNode *n, const Ctx *c, Ctx *out)
{
    *out = *c;
    if (n->kind == CSG_TRANSFORM) {
        csg_mat4_mul(&c->m, n->u.matrix, &out->m);
        csg_mat4_mul(&c->world, n->u.matrix, &out->world);
    } else if (n->kind == CSG_RESIZE) {
        CsgMat4 sm;
        resize_scale(p, n, &sm);
        csg_mat4_mul(&c->m, &sm, &out->m);
        csg_mat4_mul(&c->world, &sm, &out->world);
    } else if (n->kind == CSG_MATERIAL) {
        merge(&out->mat, &out->has_mat, n->u.material);
        if (n->u.material->set & CSG_MAT_COLOR)
            out->color_at = n;
    }
}

static void emit(Pov *p, const CsgNode *n, const Ctx *c, int depth);

/* The children of n that the kernel keeps, written one after the other; returns how many. */
static size_t kept(Pov *p, const CsgNode *n, const Ctx *k, const CsgNode **only)
{
    size_t cnt = 0;
    for (size_t i = 0; i < n->count; i++)
        if (!is_void(p, n->children[i], &k->world)) {
            if (!cnt)
                *only = n->children[i];
            cnt++;
        }
    return cnt;
}

/* The context of operand i of n (cnt operands kept): a block's operands are direct operands
 * of an intersection (all of an intersection's, a difference's base) or cutters (flipped);
 * a lone operand takes n's place. */
static void operand_ctx(const CsgNode *n, const Ctx *c, const Ctx *k, size_t i, size_t cnt,
                        Ctx *out)
{
    bool diff = n->kind == CSG_DIFFERENCE, inter = n->kind == CSG_INTERSECTION;
    *out = *k;
    if (cnt == 1) {
        out->direct = c->direct;
        return;
    }
    out->direct = inter || (diff && i == 0);
    out->flip = c->flip ^ (diff && i > 0);
}

/* Counts the uses of every subtree under its context (pass 1), as emit() will meet them. */
static void count(Pov *p, const CsgNode *n, const Ctx *c)
{
    if (p->oom || is_void(p, n, &c->world))
        return;
    if (n->kind != CSG_TRANSFORM) {
        Decl *e = decl_find(p, n, c);
        if (!e)
            return;
        e->count++;
    }
    if (csg_kind_is_solid(n->kind))
        return;
    Ctx k;
    child_ctx(p, n, c, &k);
    const CsgNode *only = NULL;
    size_t cnt = kept(p, n, &k, &only);
    for (size_t i = 0; i < n->count; i++) {
        if (is_void(p, n->children[i], &k.world))
            continue;
        Ctx ki;
        operand_ctx(n, c, &k, i, cnt, &ki);
        count(p, n->children[i], &ki);
    }
}


/* A union, difference or intersection block of n's kept children. */
static void operation(Pov *p, const CsgNode *n, const Ctx *c, const Ctx *k, int depth)
{
    FILE *f = p->out;
    const CsgNode *only = NULL;
    size_t cnt = kept(p, n, k, &only);
    bool diff = n->kind == CSG_DIFFERENCE, inter = n->kind == CSG_INTERSECTION;
    if (cnt == 1) {   /* one operand: no block (POV-Ray warns about one-child CSG) */
        Ctx one;
        operand_ctx(n, c, k, 0, 1, &one);
        emit(p, only, &one, depth);
        return;
    }
    indent(f, depth);
    fputs(diff ? "difference {\n" : inter ? "intersection {\n" : "union {\n", f);
    for (size_t i = 0; i < n->count; i++) {
        if (is_void(p, n->children[i], &k->world))
            continue;
        Ctx ki;
        operand_ctx(n, c, k, i, cnt, &ki);
        emit(p, n->children[i], &ki, depth + 1);
    }
    indent(f, depth);
    fputs("}\n", f);
}

/* Does n hold a cube or a cylinder under a transform of its own (framed: inside one
 * already)?  POV-Ray composes such a solid's transform with the one a use of a declaration
 * gives it, and rounds otherwise than the renderer, which tests the box (PK_TBOX) and rays
 * nearly tangent to the cylinder (csg/prim.c pov_cyl_span) through POV-Ray's inverse of
 * their one world matrix: such a subtree is written out at every use instead. */
static bool framed_solid(const CsgNode *n, bool framed)
{
    if (n->kind == CSG_CUBE ||
        (n->kind == CSG_CYLINDER && n->u.cylinder.r1 == n->u.cylinder.r2))
        return framed;
    if (csg_kind_is_solid(n->kind))
        return false;
    framed |= n->kind == CSG_TRANSFORM || n->kind == CSG_RESIZE;
    for (size_t i = 0; i < n->count; i++)
        if (framed_solid(n->children[i], framed))
            return true;
    return false;
}

/* Writes n as one object (pass 2): a repeated subtree as a use of its declaration. */
static void emit(Pov *p, const CsgNode *n, const Ctx *c, int depth)
{
    if (p->oom || is_void(p, n, &c->world))
        return;
    if (n->kind != CSG_TRANSFORM && !p->in_decl) {
        Decl *e = decl_find(p, n, c);
        if (!e)
            return;
        if (e->count >= 2 && !e->framed)
            e->framed = framed_solid(n, false) ? 2 : 1;
        if (e->count >= 2 && e->framed == 1) {
            if (!e->id) {   /* the body, in the subtree's own frame */
                e->id = ++p->ndecl;
                FILE *save = p->out;
                Ctx local = *c;
                csg_mat4_identity(&local.m);
                p->out = p->decls;
                p->in_decl = true;
                fprintf(p->decls, "#declare Qcsg_%d =\n", e->id);
                emit(p, n, &local, 1);
                p->in_decl = false;
                p->out = save;
            }
            indent(p->out, depth);
            fprintf(p->out, "object { Qcsg_%d", e->id);
            transform(p->out, &c->m);
            fputs(" }\n", p->out);
            return;
        }
    }
    if (csg_kind_is_solid(n->kind)) {
        solid(p, n, c, depth);
        return;
    }
    Ctx k;
    child_ctx(p, n, c, &k);
    operation(p, n, c, &k, depth);
}

/* ---- camera, lights, header ---------------------------------------------------------------- */

static void camera(const RenderCamera *c, FILE *f)
{
    fputs("camera {\n    ", f);
    fputs(c->orthographic ? "orthographic" : "perspective", f);
    fputs("\n    location ", f);
    vec(f, c->location);
    fputs("\n    direction ", f);
    vec(f, c->direction);
    fputs("\n    up ", f);
    vec(f, c->up);
    fputs("\n    right ", f);
    vec(f, c->right);
    fputs("\n}\n", f);
}

/* A parallel light: POV-Ray's L = -normalize(point_at - location).  With point_at at the
 * origin and the location 2^k v, that is exactly v/|v| (a power of two scales exactly), the
 * renderer's direction; k puts the light beyond POV-Ray's 1e7 reach, so that shadow rays are
 * as long as the renderer's. */
static void light(Pov *p, const CsgLight *l, FILE *f)
{
    fputs("light_source { ", f);
    double pos[3];
    memcpy(pos, l->position, sizeof pos);
    if (l->kind == CSG_LIGHT_DIRECTIONAL) {
        double len = v3_len(pos);
        int e = 0;
        frexp(len > 0 ? 2 * RENDER_MAX_DIST / len : 1.0, &e);
        v3_scale(pos, ldexp(1.0, e), pos);
    }
    vec(f, pos);
    fputs(", color rgb ", f);
    vecf(f, l->color);
    if (l->kind == CSG_LIGHT_DIRECTIONAL)
        fputs(" parallel point_at <0, 0, 0>", f);
    if (l->shadowless)
        fputs(" shadowless", f);
    if (l->kind == CSG_LIGHT_POINT && (l->fade_distance != 0 || l->fade_power != 0)) {
        fputs(" fade_distance ", f);
        num(f, l->fade_distance);
        fputs(" fade_power ", f);
        num(f, l->fade_power);
    } else if (l->kind == CSG_LIGHT_DIRECTIONAL && l->fade_power != 0) {
        warn_once_at(p, WARN_PAR_FADE, "qcsg does not fade directional lights; not exported",
                     "fade on a directional light", csg_light_place(p->s, l));
    }
    fputs(" }\n", f);
}

static int check_camera(const RenderCamera *c, RenderDiag *d)
{
    if (!finite3(c->location) || !finite3(c->direction) || !finite3(c->up) ||
        !finite3(c->right))
        return rdiag_error(d, RENDER_EX_SCENE, "the camera vectors are not finite numbers");
    return RENDER_OK;
}

static void header(Pov *p, const RenderCamera *c, const RenderPovOptions *o, FILE *f)
{
    fprintf(f, "// POV-Ray 3.7 scene written by qcsg%s%s for a %dx%d image.\n",
            o->source ? " from " : "", o->source ? o->source : "", o->width, o->height);
    fputs(p->mask ? "// A silhouette mask: every solid flat white, the background black.\n"
                  : "// Render: povray -A +W<w> +H<h> (the aspect ratio is fixed in the "
                    "camera).\n", f);
    fputs("#version 3.7;\n", f);
    fprintf(f, "global_settings { assumed_gamma 1.0 max_trace_level %d }\n",
            p->mask ? 1 : o->max_trace_level);
    camera(c, f);
    const CsgScene *s = p->s;
    CsgLight def[RENDER_DEFAULT_LIGHTS];
    size_t nl = s->nlights ? s->nlights : render_default_lights(c, def);
    if (!s->nlights && !p->mask)
        fputs("// no light() in the scene: the renderer's default pair, fixed to the camera\n",
              f);
    /* the mask keeps the lights, which light nothing there: POV-Ray counts them when it
       decides whether to build its bounding tree, which decides rays through box edges */
    for (size_t i = 0; i < nl; i++)
        light(p, s->nlights ? &s->lights[i] : &def[i], f);
    if (p->mask) {
        fputs("background { rgb <0, 0, 0> }\n", f);
        fputs("#default { texture { pigment { rgb <1, 1, 1> } finish { ambient 1 diffuse 0 "
              "} } }\n", f);
        return;
    }
    double face[3], cut[3], bg[3];
    render_scheme_colors(face, cut, bg);
    fputs("background { rgb ", f);
    vecf(f, s->has_background ? s->background : bg);
    fputs(s->has_background ? " }\n" : " }  // OpenSCAD's #ffffe5\n", f);
}

/* The kernel's top level is POV-Ray's union for every ray, but a union under a difference or
 * an intersection is a merged solid: an eye inside one of its solids where it meets another
 * sees no surface inside the other, where POV-Ray's union shows them. */
static void inside_warning(Pov *p, const RenderCamera *c, const RenderPovOptions *o)
{
    if (o->world && csg_world_inside_nested_overlap(o->world, c->location))
        rdiag_warn(p->d, "the camera is inside a solid of a union under a difference or "
                   "intersection: qcsg merges that union's solids, POV-Ray's union keeps "
                   "each one's surfaces, so surfaces inside its other solids may show in "
                   "POV-Ray only");
}

/* ---- entry points ---------------------------------------------------------------------------- */

static int export(const CsgScene *s, const RenderCamera *c, const RenderPovOptions *o,
                  FILE *f, RenderDiag *d)
{
    int rc = check_camera(c, d);
    if (rc)
        return rc;
    Pov p;
    memset(&p, 0, sizeof p);
    p.d = d;
    p.s = s;
    p.mem = o->mem;
    p.mask = o->mask;
    p.lights = s->nlights > 0;
    p.world = o->world != NULL;
    double bg[3];
    render_scheme_colors(p.face, p.cut, bg);
    for (int i = 0; i < 3; i++) {
        p.face[i] = as_float(p.face[i]);
        p.cut[i] = as_float(p.cut[i]);
    }
    char *dbuf = NULL, *obuf = NULL;
    size_t dlen = 0, olen = 0;
    p.decls = open_memstream(&dbuf, &dlen);
    p.out = open_memstream(&obuf, &olen);
    if (!p.decls || !p.out) {
        p.oom = true;
    } else {
        Ctx top;
        memset(&top, 0, sizeof top);
        csg_mat4_identity(&top.m);
        csg_mat4_identity(&top.world);
        for (size_t i = 0; i < s->count; i++)
            count(&p, s->roots[i], &top);
        /* top level: separate objects, POV-Ray's union (see docs/pov.md) */
        for (size_t i = 0; i < s->count; i++)
            emit(&p, s->roots[i], &top, 0);
        inside_warning(&p, c, o);
    }
    if (p.decls)
        fclose(p.decls);
    if (p.out)
        fclose(p.out);
    int braces = brace_depth(dbuf, dlen), ob = brace_depth(obuf, olen);
    if (!p.oom && (braces > ob ? braces : ob) >= POV_MAX_BRACES)
        rdiag_warn(d, "the scene's CSG nests %d braces deep: POV-Ray 3.7 warns \"Too many "
                   "nested '{' braces\" at each brace %d or more deep (it reads the scene "
                   "all the same)", braces > ob ? braces : ob, POV_MAX_BRACES);
    csg_mem_free(p.mem, p.tab, p.cap * sizeof *p.tab);
    csg_mem_free(p.mem, p.memo, p.memo_cap * sizeof *p.memo);
    if (!p.oom) {
        header(&p, c, o, f);
        if (dlen)
            fwrite(dbuf, 1, dlen, f);
        fwrite(obuf, 1, olen, f);
    }
    free(dbuf);
    free(obuf);
    if (p.oom)
        return rdiag_error(d, RENDER_EX_INTERNAL, "out of memory writing the POV-Ray scene");
    return RENDER_OK;
}

/* The deepest the braces of buf[0..n) nest, past // comments (the exporter writes no
 * strings). */
static int brace_depth(const char *buf, size_t n)
{
    int depth = 0, deepest = 0;
    for (size_t i = 0; buf && i < n; i++) {
        if (buf[i] == '/' && i + 1 < n && buf[i + 1] == '/') {
            while (i < n && buf[i] != '\n')
                i++;
        } else if (buf[i] == '{') {
            if (++depth > deepest)
                deepest = depth;
        } else if (buf[i] == '}') {
            depth--;
        }
    }
    return deepest;
}

void render_pov_options_init(RenderPovOptions *o)
{
    memset(o, 0, sizeof *o);
    o->width = 800;
    o->height = 600;
    o->max_trace_level = RENDER_TRACE_LEVEL_DEFAULT;
}

int render_pov_write(const CsgScene *s, const RenderCamera *c, const RenderPovOptions *o,
                     FILE *f, RenderDiag *d)
{
    errno = 0;
    int rc = export(s, c, o, f, d);
    if (rc == RENDER_OK && (ferror(f) || fflush(f) != 0))
        return rdiag_error(d, RENDER_EX_IO, "cannot write the POV-Ray scene: %s",
                           strerror(errno ? errno : EIO));
    return rc;
}

int render_pov_export(const CsgScene *s, const RenderCamera *c, const RenderPovOptions *o,
                      const char *path, RenderDiag *d)
{
    if (!strcmp(path, "-"))
        return render_pov_write(s, c, o, stdout, d);
    size_t n = strlen(path) + 12;
    char *tmp = malloc(n);
    if (!tmp)
        return rdiag_error(d, RENDER_EX_INTERNAL, "out of memory");
    snprintf(tmp, n, "%s.tmpXXXXXX", path);
    int fd = mkstemp(tmp);
    FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
    if (!f) {
        int e = errno;
        if (fd >= 0) {
            close(fd);
            remove(tmp);
        }
        free(tmp);
        return rdiag_error(d, RENDER_EX_IO, "cannot write '%s': %s", path, strerror(e));
    }
    int rc = render_pov_write(s, c, o, f, d);
    int e = 0;
    if (fsync(fileno(f)) != 0 && rc == RENDER_OK)
        e = errno;
    if (fclose(f) != 0 && rc == RENDER_OK && !e)
        e = errno;
    if (rc == RENDER_OK && !e) {
        mode_t um = umask(0);
        umask(um);
        if (chmod(tmp, 0666 & ~um) != 0 || rename(tmp, path) != 0)
            e = errno;
    }
    if (rc != RENDER_OK || e)
        remove(tmp);
    free(tmp);
    if (rc == RENDER_OK && e)
        return rdiag_error(d, RENDER_EX_IO, "cannot write '%s': %s", path, strerror(e));
    return rc;
}
