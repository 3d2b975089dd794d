/* modules.c - the builtin modules that make geometry: OpenSCAD's solids, transforms, colour
 * and booleans, qcsg's quadrics and material, and the scene statements camera, light and
 * background.  Each reads its arguments OpenSCAD's way and appends scene nodes. */
#include "interp.h"

#include <limits.h>
#include <math.h>
#include <string.h>
#include <sys/stat.h>

bool color_parse(const char *s, double rgba[4]);

enum { MAX_PARAMS = 16 };

/* Arguments of a builtin module matched to its parameter names (positional, then named). */
typedef struct Args {
    Value v[MAX_PARAMS];
    bool given[MAX_PARAMS];
    Span sp[MAX_PARAMS];
    CallArgs call;
    Env *dyn;         /* the scope with the call's $-arguments bound */
} Args;

static void mesh_shading(Lang *L, const Args *a, int kn, int kc, CsgNode *n);

/* Matches the call's arguments to names: the first npos names take positional arguments
 * in order, all of them named ones; $-arguments are bound in a->dyn. */
static void args_get_pos(Lang *L, const Inst *in, Env *env, const char *const *names,
                         size_t npos, Args *a)
{
    memset(a->given, 0, sizeof a->given);
    for (int k = 0; k < MAX_PARAMS; k++)  /* parameters not given read as undef */
        a->v[k] = val_undef();
    callargs_eval(L, &in->args, env, in->span, &a->call);
    a->dyn = env_new(L, env, env, NULL);
    size_t np = 0;
    while (names[np])
        np++;
    size_t pos = 0;
    bool extra = false;
    for (size_t i = 0; i < a->call.count; i++) {
        const Atom *n = a->call.names[i];
        size_t k = np;
        if (!n) {
            k = pos++;
            if (k >= np || k >= npos) {
                if (!extra)  /* one warning however many: OpenSCAD's */
                    warn(L, in->span, "Too many unnamed arguments supplied");
                extra = true;
                continue;
            }
        } else if (n->dollar) {
            for (size_t j = 0; j < a->dyn->count; j++)
                if (a->dyn->vars[j].name == n)
                    warn(L, in->span, "argument %s supplied more than once", n->name);
            env_set(L, a->dyn, n, val_retain(a->call.vals[i]));
            continue;
        } else {
            for (k = 0; k < np && strcmp(names[k], n->name); k++)
                ;
            if (k == np) {
                warn(L, a->call.spans[i], "variable %s not specified as parameter", n->name);
                continue;
            }
            if (a->given[k])
                warn(L, in->span, "argument %s supplied more than once", n->name);
        }
        a->v[k] = a->call.vals[i];
        a->given[k] = true;
        a->sp[k] = a->call.spans[i];
    }
}

/* Every name takes positional arguments too. */
static void args_get(Lang *L, const Inst *in, Env *env, const char *const *names, Args *a)
{
    args_get_pos(L, in, env, names, MAX_PARAMS, a);
}

static void args_fini(Lang *L, Args *a)
{
    callargs_fini(L, &a->call);
    env_release(L, a->dyn);
}

static double num_or(const Args *a, int k, double def)
{
    return a->given[k] && a->v[k].type == VAL_NUM ? a->v[k].u.n : def;
}

static bool is_num(const Args *a, int k) { return a->given[k] && a->v[k].type == VAL_NUM; }

/* num_or for qcsg's own modules, which have no OpenSCAD behaviour to keep: an argument that
 * is neither a number nor undef warns at its place, naming what is used instead. */
static double ext_num(Lang *L, const Args *a, int k, const char *module,
                      const char *const *names, double def)
{
    if (a->given[k] && a->v[k].type != VAL_NUM && a->v[k].type != VAL_UNDEF)
        warn(L, a->sp[k], "%s(%s=...) expects a number; using %g", module, names[k], def);
    return num_or(a, k, def);
}

static double dyn_num(Env *env, const Atom *name, double def)
{
    Binding *b = env_lookup(env, name);
    return b && b->v.type == VAL_NUM ? b->v.u.n : def;
}

/* $fn, $fa, $fs as OpenSCAD reads them for a primitive: a non-number is 0, and $fa and
 * $fs below 0.01 are clamped to it with a warning ($fs checked first). */
static CsgFrag frag(Lang *L, Env *env, Span sp)
{
    CsgFrag f;
    f.fn = dyn_num(env, L->a->fn, 0.0);
    f.fa = dyn_num(env, L->a->fa, 0.0);
    f.fs = dyn_num(env, L->a->fs, 0.0);
    if (f.fs < 0.01) {
        warn(L, sp, "$fs too small - clamping to %f", 0.01);
        f.fs = 0.01;
    }
    if (f.fa < 0.01) {
        warn(L, sp, "$fa too small - clamping to %f", 0.01);
        f.fa = 0.01;
    }
    return f;
}

bool val_to_vec3(Value v, double out[3], bool allow2)
{
    if (v.type != VAL_VEC)
        return false;
    size_t n = v.u.v->count;
    if (!(n == 3 || (allow2 && n == 2)))
        return false;
    for (size_t i = 0; i < n; i++) {
        if (v.u.v->items[i].type != VAL_NUM)
            return false;
        out[i] = v.u.v->items[i].u.n;
    }
    if (n == 2)
        out[2] = 0.0;
    return true;
}

/* The text of a value for a warning, as OpenSCAD quotes arguments. */
static void val_text(Lang *L, Value v, char *out, size_t n)
{
    Buf b;
    buf_init(&b, L);
    val_print(&b, v, true);
    snprintf(out, n, "%s", b.p ? b.p : "");
    buf_fini(&b);
}

static void leaf(Lang *L, CsgNode *n, const Inst *in, NodeList *out)
{
    if (in->children && in->children->ninsts)
        warn(L, in->span, "module %s() does not support child modules", in->name->name);
    nodes_push(L, out, n);
}

/* ---- OpenSCAD solids --------------------------------------------------------------------- */

static void m_cube(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"size", "center", NULL};
    Args a;
    args_get_pos(L, in, env, names, 2, &a);
    CsgNode *n = node_make(L, CSG_CUBE, NULL, in->span);
    n->u.cube.size[0] = n->u.cube.size[1] = n->u.cube.size[2] = 1.0;
    if (is_num(&a, 0)) {
        n->u.cube.size[0] = n->u.cube.size[1] = n->u.cube.size[2] = a.v[0].u.n;
    } else if (a.v[0].type != VAL_UNDEF && !val_to_vec3(a.v[0], n->u.cube.size, false)) {
        char t[200];
        val_text(L, a.v[0], t, sizeof t);
        warn(L, in->span, "Unable to convert cube(size=%s, ...) parameter to a number or a "
             "vec3 of numbers", t);
    }
    n->u.cube.center = a.given[1] && a.v[1].type == VAL_BOOL && a.v[1].u.b;
    args_fini(L, &a);
    leaf(L, n, in, out);
}

/* The radius from parameters r and d (at indices r, d of a): the diameter wins, with
 * OpenSCAD's warning naming both.  *set tells whether either was a number. */
static double radius(Lang *L, const Args *a, const char *const *names, int r, int d,
                     double def, Span sp, bool *set)
{
    *set = is_num(a, d) || is_num(a, r);
    if (is_num(a, d)) {
        if (is_num(a, r))
            warn(L, sp, "Ignoring radius variable '%s' as diameter '%s' is defined too.",
                 names[r], names[d]);
        return a->v[d].u.n / 2.0;
    }
    return is_num(a, r) ? a->v[r].u.n : def;
}

static void m_sphere(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"r", "d", NULL};
    Args a;
    args_get_pos(L, in, env, names, 1, &a);
    CsgNode *n = node_make(L, CSG_SPHERE, NULL, in->span);
    bool set;
    n->u.sphere.r = radius(L, &a, names, 0, 1, 1.0, in->span, &set);
    n->u.sphere.frag = frag(L, a.dyn, in->span);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

/* cylinder(h, r1, r2, center) and qcsg's cone (r2 = 0 by default): r or d set both ends,
 * r1/d1 and r2/d2 override them, diameters win over radii; OpenSCAD's warnings. */
static void cylinder_like(Lang *L, const Inst *in, Env *env, NodeList *out, bool cone)
{
    static const char *const names[] = {"h", "r1", "r2", "center", "r", "d", "d1", "d2",
                                        "open", NULL};
    Args a;
    args_get_pos(L, in, env, names, 4, &a);
    CsgNode *n = node_make(L, CSG_CYLINDER, NULL, in->span);
    n->u.cylinder.h = num_or(&a, 0, 1.0);
    bool rset, r1set, r2set;
    double r = radius(L, &a, names, 4, 5, 1.0, in->span, &rset);
    n->u.cylinder.r1 = radius(L, &a, names, 1, 6, r, in->span, &r1set);
    n->u.cylinder.r2 = radius(L, &a, names, 2, 7, cone ? 0.0 : r, in->span, &r2set);
    if (rset && (r1set || r2set))
        warn(L, in->span, "Cylinder parameters ambiguous");
    n->u.cylinder.center = a.given[3] && a.v[3].type == VAL_BOOL && a.v[3].u.b;
    n->u.cylinder.open = a.given[8] && val_truthy(a.v[8]);
    n->u.cylinder.frag = frag(L, a.dyn, in->span);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

static void m_cylinder(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    cylinder_like(L, in, env, out, false);
}

static void m_cone(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    cylinder_like(L, in, env, out, true);
}

/* Face index iv of a mesh of np points into *out; false (with OpenSCAD's warning) when it is
 * not a number or out of bounds, and the index is left out. */
static bool point_index(Lang *L, const Inst *in, Value iv, size_t np, uint32_t *out)
{
    double d = iv.type == VAL_NUM ? iv.u.n : -1.0;
    if (!(d >= 0 && d < (double)np)) {
        char t[40];
        warn(L, in->span, "Point index %s is out of bounds",
             iv.type == VAL_NUM ? lang_format_number(d, t) : "(not a number)");
        return false;
    }
    *out = (uint32_t)d;
    return true;
}

/* points: [[x,y,z], ...]; faces: [[i, j, k, ...], ...] with indices in range. */
static void m_polyhedron(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"points", "faces", "convexity", "triangles",
                                        "normals", "crease_angle", NULL};
    Args a;
    args_get_pos(L, in, env, names, 3, &a);
    CsgNode *n = node_make(L, CSG_POLYHEDRON, NULL, in->span);
    CsgArena *ar = &L->scene->arena;
    Value pts = a.v[0], faces = a.given[1] ? a.v[1] : a.v[3];
    if (!a.given[1] && a.given[3])
        diag_at(L, LANG_DEPRECATED, (Span){0}, "polyhedron(triangles=[]) will be removed in "
                "future releases. Use polyhedron(faces=[]) instead.");
    n->u.poly.convexity = num_or(&a, 2, 1.0);
    if (pts.type == VAL_VEC) {
        size_t np = pts.u.v->count;
        double *p = csg_arena_alloc(ar, (np ? np : 1) * 3 * sizeof *p);
        if (!p)
            lang_oom(L, in->span);
        for (size_t i = 0; i < np; i++)
            if (!val_to_vec3(pts.u.v->items[i], p + 3 * i, false)) {
                char t[200];
                val_text(L, pts.u.v->items[i], t, sizeof t);
                warn(L, a.sp[0], "Unable to convert points[%zu] = %s to a vec3 of numbers", i,
                     t);
                memset(p + 3 * i, 0, 3 * sizeof *p);
            }
        n->u.poly.points = p;
        n->u.poly.npoints = np;
    } else if (a.given[0]) {
        warn(L, a.sp[0], "Unable to convert points = %s to a vector of coordinates",
             val_type_name(pts.type));
    }
    if (faces.type == VAL_VEC) {
        size_t nf = faces.u.v->count, total = 0;
        for (size_t f = 0; f < nf; f++)
            if (faces.u.v->items[f].type == VAL_VEC)
                total += faces.u.v->items[f].u.v->count;
        uint32_t *idx = csg_arena_alloc(ar, (total ? total : 1) * sizeof *idx);
        uint32_t *start = csg_arena_alloc(ar, (nf + 1) * sizeof *start);
        if (!idx || !start)
            lang_oom(L, in->span);
        size_t k = 0, kept = 0;
        for (size_t f = 0; f < nf; f++) {
            Value fv = faces.u.v->items[f];
            if (fv.type != VAL_VEC)
                continue;
            start[kept++] = (uint32_t)k;
            for (size_t j = 0; j < fv.u.v->count; j++) {
                if (point_index(L, in, fv.u.v->items[j], n->u.poly.npoints, &idx[k]))
                    k++;
            }
        }
        start[kept] = (uint32_t)k;
        n->u.poly.indices = idx;
        n->u.poly.face_start = start;
        n->u.poly.nfaces = kept;
    }
    mesh_shading(L, &a, 4, 5, n);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

/* ---- meshes: qcsg's shading arguments, import(), polygon3d() -----------------------------
 * (docs/language.md 19.14) */

/* normals = one [x, y, z] per point (kn < 0: not a parameter); crease_angle = degrees in (0, 180].  Either turns on
 * smooth shading; a bad value warns and leaves the mesh flat. */
static void mesh_shading(Lang *L, const Args *a, int kn, int kc, CsgNode *n)
{
    size_t np = n->u.poly.npoints;
    Value v = kn >= 0 ? a->v[kn] : val_undef();
    if (kn >= 0 && a->given[kn] && v.type != VAL_UNDEF) {
        double *nv = v.type == VAL_VEC && v.u.v->count == np && np
                         ? csg_arena_alloc(&L->scene->arena, 3 * np * sizeof *nv) : NULL;
        if (v.type == VAL_VEC && v.u.v->count == np && np && !nv)
            lang_oom(L, a->sp[kn]);
        for (size_t i = 0; nv && i < np; i++)
            if (!val_to_vec3(v.u.v->items[i], nv + 3 * i, false) ||
                !(nv[3 * i] != 0 || nv[3 * i + 1] != 0 || nv[3 * i + 2] != 0))
                nv = NULL;
        if (nv)
            n->u.poly.normals = nv;
        else
            warn(L, a->sp[kn], "normals must be a list of %zu non-zero [x, y, z] vectors, one "
                 "per point: shading the mesh flat", np);
    }
    if (a->given[kc] && a->v[kc].type != VAL_UNDEF) {
        if (is_num(a, kc) && a->v[kc].u.n > 0 && a->v[kc].u.n <= 180)
            n->u.poly.crease = a->v[kc].u.n;
        else
            warn(L, a->sp[kc], "crease_angle must be a number of degrees above 0 and at most "
                 "180: shading the mesh flat");
    }
}

/* Folder dir joined to a relative name, in the parse arena. */
static const char *in_dir(Lang *L, Span sp, const char *dir, const char *name)
{
    if (name[0] == '/' || !strcmp(dir, "."))
        return name;
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = csg_arena_alloc(&L->parse, n);
    if (!p)
        lang_oom(L, sp);
    snprintf(p, n, "%s/%s", dir, name);
    return p;
}

/* The folder a relative import() name is found in, as OpenSCAD 2021.01 finds it: that of the
 * file the call is written in, or, as an included file is pasted text, of the file that
 * includes it, up to the main script or a used file.  Joined to name. */
static const char *import_path(Lang *L, Span sp, const char *name)
{
    const Source *s = L->sources[sp.file];
    while (s->included_from)
        s = L->sources[s->included_from - 1];
    return in_dir(L, sp, s->dir, name);
}

/* import(file, layer, convexity, origin, scale): an STL or OFF mesh, as a polyhedron. */
static void m_import(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"file", "layer", "convexity", "origin", "scale",
                                        "width", "height", "filename", "center", "dpi", "id",
                                        "crease_angle", NULL};
    Args a;
    args_get_pos(L, in, env, names, 5, &a);
    Value f = a.given[0] ? a.v[0] : a.v[7];
    if (f.type != VAL_STR) {
        args_fini(L, &a);
        lang_raise(L, in->span, "import() needs the name of an .stl or .off file, as file = "
                   "\"name\"");
    }
    CsgArena *ar = &L->scene->arena;
    CsgNode *n = node_make(L, CSG_POLYHEDRON, NULL, in->span);
    CsgImport *im = csg_arena_alloc(ar, sizeof *im);
    char *file = csg_arena_strndup(ar, f.u.s->s, f.u.s->len);
    if (!im || !file)
        lang_oom(L, in->span);
    const char *path = import_path(L, in->span, file);
    im->file = source_path_from_main(L, path, &L->scene->arena, in->span);
    im->layer = a.v[1].type == VAL_STR ? csg_arena_strndup(ar, a.v[1].u.s->s, a.v[1].u.s->len)
                                       : "";
    if (!im->layer)
        lang_oom(L, in->span);
    double o[3] = {0, 0, 0};
    if (a.given[3] && val_to_vec3(a.v[3], o, true) && a.v[3].u.v->count == 2)
        memcpy(im->origin, o, sizeof im->origin);
    im->scale = num_or(&a, 4, 1.0);
    im->frag = frag(L, a.dyn, in->span);
    n->u.poly.convexity = num_or(&a, 2, 1.0);
    n->u.poly.import = im;
    struct stat st;
    if (stat(path, &st) == 0)
        im->timestamp = (int64_t)st.st_mtime;
    char msg[300];
    if (!import_mesh(L, path, n, msg, sizeof msg)) {
        args_fini(L, &a);
        /* a library's own file, which OpenSCAD does not look for beside an included file */
        const char *near = in_dir(L, in->span, L->sources[in->span.file]->dir, file);
        if (strcmp(near, path) && stat(near, &st) == 0)
            lang_raise(L, in->span, "import(\"%s\"): %s (an included file's import() takes "
                       "names from the folder of the script including it, as OpenSCAD's does: "
                       "'%s' is not looked at)", file, msg, near);
        lang_raise(L, in->span, "import(\"%s\"): %s", file, msg);
    }
    mesh_shading(L, &a, -1, 11, n);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

/* polygon3d(points, paths, rule): one planar polygon in space, a surface.  paths (default:
 * all points in order) are loops of point indices: an outline and holes, or overlapping
 * loops, combined by the rule "evenodd" (default) or "nonzero". */
static void m_polygon3d(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"points", "paths", "rule", NULL};
    Args a;
    args_get_pos(L, in, env, names, 2, &a);
    CsgArena *ar = &L->scene->arena;
    CsgNode *n = node_make(L, CSG_POLYHEDRON, NULL, in->span);
    n->u.poly.polygon = true;
    n->u.poly.convexity = 1;
    Value pts = a.v[0], paths = a.v[1];
    size_t np = pts.type == VAL_VEC ? pts.u.v->count : 0;
    if (pts.type != VAL_VEC && a.given[0])
        warn(L, a.sp[0], "polygon3d(points = ...) expects a list of [x, y, z] points");
    double *p = csg_arena_alloc(ar, (np ? np : 1) * 3 * sizeof *p);
    size_t total = 0, nf = 1;
    if (paths.type == VAL_VEC) {
        nf = paths.u.v->count;
        for (size_t i = 0; i < nf; i++)
            total += paths.u.v->items[i].type == VAL_VEC ? paths.u.v->items[i].u.v->count : 0;
    } else {
        total = np;
    }
    uint32_t *idx = csg_arena_alloc(ar, (total ? total : 1) * sizeof *idx);
    uint32_t *start = csg_arena_alloc(ar, (nf + 1) * sizeof *start);
    if (!p || !idx || !start)
        lang_oom(L, in->span);
    for (size_t i = 0; i < np; i++)
        if (!val_to_vec3(pts.u.v->items[i], p + 3 * i, true)) {
            char t[200];
            val_text(L, pts.u.v->items[i], t, sizeof t);
            warn(L, a.sp[0], "Unable to convert points[%zu] = %s to a vec3 of numbers", i, t);
        }
    size_t k = 0, kept = 0;
    for (size_t f = 0; f < nf; f++) {
        Value fv = paths.type == VAL_VEC ? paths.u.v->items[f] : val_undef();
        if (paths.type == VAL_VEC && fv.type != VAL_VEC)
            continue;
        start[kept++] = (uint32_t)k;
        size_t cnt = paths.type == VAL_VEC ? fv.u.v->count : np;
        for (size_t j = 0; j < cnt; j++) {
            Value iv = paths.type == VAL_VEC ? fv.u.v->items[j] : val_num((double)j);
            if (point_index(L, in, iv, np, &idx[k]))
                k++;
        }
    }
    start[kept] = (uint32_t)k;
    n->u.poly.points = p;
    n->u.poly.npoints = np;
    n->u.poly.indices = idx;
    n->u.poly.face_start = start;
    n->u.poly.nfaces = kept;
    if (a.given[2]) {
        Value r = a.v[2];
        if (r.type == VAL_STR && !strcmp(r.u.s->s, "nonzero"))
            n->u.poly.rule = CSG_RULE_NONZERO;
        else if (!(r.type == VAL_STR && !strcmp(r.u.s->s, "evenodd")))
            warn(L, a.sp[2], "polygon3d(rule = ...) is \"evenodd\" or \"nonzero\": using "
                 "\"evenodd\"");
    }
    args_fini(L, &a);
    leaf(L, n, in, out);
}

/* ---- transforms --------------------------------------------------------------------------
 * Each transform becomes one matrix node.  scale and rotate multiply their 3x3 part onto
 * the identity as OpenSCAD's Eigen product does, so an infinite or nan entry spreads nan
 * along its column (0 * inf is nan) exactly as in OpenSCAD's tree. */

static void transform(Lang *L, const Inst *in, Env *env, const CsgMat4 *m, NodeList *out)
{
    CsgMat4 *mm = csg_arena_alloc(&L->scene->arena, sizeof *mm);
    if (!mm)
        lang_oom(L, in->span);
    *mm = *m;
    NodeList kids = {0};
    exec_children(L, in->children, env, &kids);
    CsgNode *n = node_make(L, CSG_TRANSFORM, &kids, in->span);
    nodes_fini(L, &kids);
    n->u.matrix = mm;
    nodes_push(L, out, n);
}

/* m = the identity with linear part I * lin, multiplied out in full. */
static void linear_part(CsgMat4 *m, double lin[3][3])
{
    csg_mat4_identity(m);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            double s = 0.0;
            for (int k = 0; k < 3; k++)
                s += (i == k ? 1.0 : 0.0) * lin[k][j];
            m->m[i][j] = s;
        }
}

/* Warns "Unable to convert NAME(value) parameter to WHAT". */
static void unconvertible(Lang *L, const Inst *in, Value v, const char *what)
{
    char t[200];
    val_text(L, v, t, sizeof t);
    warn(L, in->span, "Unable to convert %s(%s) parameter to %s", in->name->name, t, what);
}

static bool all_finite(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

static void m_translate(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"v", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgMat4 m;
    csg_mat4_identity(&m);
    double v[3];
    if (val_to_vec3(a.v[0], v, true) && all_finite(v)) {
        m.m[0][3] = v[0];
        m.m[1][3] = v[1];
        m.m[2][3] = v[2];
    } else {
        unconvertible(L, in, a.v[0], "a vec3 or vec2 of numbers");
    }
    args_fini(L, &a);
    transform(L, in, env, &m, out);
}

/* Rotation by deg about the unit axis (x, y, z); exact at multiples of 90 degrees. */
static void axis_rotation(double deg, double x, double y, double z, double r[3][3])
{
    double c = deg_cos(deg), s = deg_sin(deg), t = 1.0 - c;
    r[0][0] = t * x * x + c;     r[0][1] = t * x * y - s * z; r[0][2] = t * x * z + s * y;
    r[1][0] = t * x * y + s * z; r[1][1] = t * y * y + c;     r[1][2] = t * y * z - s * x;
    r[2][0] = t * x * z - s * y; r[2][1] = t * y * z + s * x; r[2][2] = t * z * z + c;
}

/* The angles of rotate([ax, ay, az]), read as OpenSCAD reads them: from the last element
 * to the first, an element that is not a number repeating the one after it (0 after the
 * last).  Returns false (OpenSCAD warns) for a bad element, a non-finite angle or more
 * than three elements; the angles are used all the same. */
static bool rotation_angles(const Vec *v, double ang[3])
{
    bool ok = v->count <= 3;
    double carry = 0.0;
    ang[0] = ang[1] = ang[2] = 0.0;
    for (size_t i = v->count < 3 ? v->count : 3; i-- > 0;) {
        if (v->items[i].type == VAL_NUM)
            carry = v->items[i].u.n;
        else
            ok = false;
        ok = ok && isfinite(carry);
        ang[i] = carry;
    }
    return ok;
}

/* Rz(az) * Ry(ay) * Rx(ax), written out. */
static void euler_rotation(const double ang[3], double r[3][3])
{
    double sx = deg_sin(ang[0]), cx = deg_cos(ang[0]);
    double sy = deg_sin(ang[1]), cy = deg_cos(ang[1]);
    double sz = deg_sin(ang[2]), cz = deg_cos(ang[2]);
    r[0][0] = cy * cz; r[0][1] = cz * sx * sy - cx * sz; r[0][2] = cx * cz * sy + sx * sz;
    r[1][0] = cy * sz; r[1][1] = cx * cz + sx * sy * sz; r[1][2] = -cz * sx + cx * sy * sz;
    r[2][0] = -sy;     r[2][1] = cy * sx;                r[2][2] = cx * cy;
}

/* rotate(a, v) with a finite number a: about v (vec3 or vec2; a bad v means z). */
static bool axis_angle(double deg, const double axis[3], double r[3][3])
{
    double sq = axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2];
    if (sq == 0.0)
        return false;  /* no axis: the identity */
    double len = sqrt(sq);
    axis_rotation(deg, axis[0] / len, axis[1] / len, axis[2] / len, r);
    return true;
}

/* rotate(a) / rotate(a, v).  v = undef counts as not given.  OpenSCAD's warnings: for a
 * vector a, one about bad angles (naming v too) or else one that v is ignored; for any
 * other a, one naming whichever of a (not a finite number) and v (not a vector) is bad. */
static void m_rotate(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"a", "v", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgMat4 m;
    csg_mat4_identity(&m);
    double r[3][3], axis[3] = {0, 0, 1};
    char ta[200], tv[200];
    bool has_v = a.v[1].type != VAL_UNDEF;
    val_text(L, a.v[0], ta, sizeof ta);
    val_text(L, a.v[1], tv, sizeof tv);
    if (a.v[0].type == VAL_VEC) {
        double ang[3];
        if (!rotation_angles(a.v[0].u.v, ang))
            warn(L, in->span, "Problem converting rotate(a=%s%s%s) parameter", ta,
                 has_v ? ", v=" : "", has_v ? tv : "");
        else if (has_v)
            warn(L, in->span, "When parameter a is supplied as vector, v is ignored "
                 "rotate(a=%s, v=%s)", ta, tv);
        euler_rotation(ang, r);
        linear_part(&m, r);
    } else {
        bool a_ok = a.v[0].type == VAL_NUM && isfinite(a.v[0].u.n);
        bool v_ok = !has_v || val_to_vec3(a.v[1], axis, true);
        if (!v_ok) {
            axis[0] = axis[1] = 0.0;
            axis[2] = 1.0;
        }
        if (!a_ok && !v_ok)
            warn(L, in->span, "Problem converting rotate(a=%s, v=%s) parameter", ta, tv);
        else if (!a_ok)
            warn(L, in->span, "Problem converting rotate(a=%s) parameter", ta);
        else if (!v_ok)
            warn(L, in->span, "Problem converting rotate(..., v=%s) parameter", tv);
        if (a_ok && axis_angle(a.v[0].u.n, axis, r))
            linear_part(&m, r);
    }
    args_fini(L, &a);
    transform(L, in, env, &m, out);
}

static void m_scale(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"v", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    double v[3] = {1, 1, 1};
    if (is_num(&a, 0)) {
        v[0] = v[1] = v[2] = a.v[0].u.n;
    } else if (val_to_vec3(a.v[0], v, true)) {
        if (a.v[0].u.v->count == 2)
            v[2] = 1.0;
    } else {
        unconvertible(L, in, a.v[0], "a number, a vec3 or vec2 of numbers or a number");
        v[0] = v[1] = v[2] = 1.0;
    }
    double d[3][3] = {{v[0], 0, 0}, {0, v[1], 0}, {0, 0, v[2]}};
    CsgMat4 m;
    linear_part(&m, d);
    args_fini(L, &a);
    transform(L, in, env, &m, out);
}

/* mirror(n): I - 2 n n^T / |n|^2; [0, 0, 0] is the identity, and a bad n mirrors in x, as
 * OpenSCAD's default [1, 0, 0] does. */
static void m_mirror(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"v", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgMat4 m;
    csg_mat4_identity(&m);
    double v[3];
    if (!val_to_vec3(a.v[0], v, true)) {
        unconvertible(L, in, a.v[0], "a vec3 or vec2 of numbers");
        v[0] = 1.0;
        v[1] = v[2] = 0.0;
    }
    if (v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0) {
        double l2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        for (int i = 0; i < 3; i++)  /* set directly: OpenSCAD does not multiply here */
            for (int j = 0; j < 3; j++)
                m.m[i][j] = (i == j) - 2.0 * v[i] * v[j] / l2;
    }
    args_fini(L, &a);
    transform(L, in, env, &m, out);
}

/* multmatrix(m): rows of up to four numbers, missing entries from the identity; a bottom
 * right entry other than 1 divides the whole matrix (even 0 or nan, as in OpenSCAD). */
static void m_multmatrix(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"m", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgMat4 m;
    csg_mat4_identity(&m);
    if (a.v[0].type == VAL_VEC) {
        const Vec *rows = a.v[0].u.v;
        for (size_t i = 0; i < 4 && i < rows->count; i++) {
            if (rows->items[i].type != VAL_VEC)
                continue;
            const Vec *r = rows->items[i].u.v;
            for (size_t j = 0; j < 4 && j < r->count; j++)
                if (r->items[j].type == VAL_NUM)
                    m.m[i][j] = r->items[j].u.n;
        }
        double w = m.m[3][3];
        if (w != 1.0)
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++)
                    m.m[i][j] /= w;
    }
    args_fini(L, &a);
    transform(L, in, env, &m, out);
}

/* resize(newsize, auto): newsize is read element by element (a non-number is 0, anything
 * but a vector gives [0, 0, 0]); auto is a bool for every axis or a vector of truths. */
static void m_resize(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"newsize", "auto", "convexity", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    double size[3] = {0, 0, 0}, au[3] = {0, 0, 0};
    if (a.v[0].type == VAL_VEC)
        for (size_t i = 0; i < 3 && i < a.v[0].u.v->count; i++)
            if (a.v[0].u.v->items[i].type == VAL_NUM)
                size[i] = a.v[0].u.v->items[i].u.n;
    if (a.v[1].type == VAL_BOOL) {
        au[0] = au[1] = au[2] = a.v[1].u.b;
    } else if (a.v[1].type == VAL_VEC) {
        for (size_t i = 0; i < 3 && i < a.v[1].u.v->count; i++)
            au[i] = val_truthy(a.v[1].u.v->items[i]);
    }
    /* convexity as OpenSCAD keeps it: the number cast to int (INT_MIN out of range), shown
     * unsigned (-4 is 4294967292); 0 unless a number */
    double c = num_or(&a, 2, 0.0);
    int ci = c > -2147483649.0 && c < 2147483648.0 ? (int)c : INT_MIN;
    args_fini(L, &a);
    NodeList kids = {0};
    exec_children(L, in->children, env, &kids);
    CsgNode *n = node_make(L, CSG_RESIZE, &kids, in->span);
    nodes_fini(L, &kids);
    memcpy(n->u.resize.size, size, sizeof size);
    memcpy(n->u.resize.autosz, au, sizeof au);
    n->u.resize.convexity = (uint32_t)ci;
    nodes_push(L, out, n);
}

/* ---- colour and material ----------------------------------------------------------------- */

static void material_node(Lang *L, const Inst *in, Env *env, const CsgMaterial *mat,
                          NodeList *out)
{
    CsgMaterial *m = csg_arena_alloc(&L->scene->arena, sizeof *m);
    if (!m)
        lang_oom(L, in->span);
    *m = *mat;
    NodeList kids = {0};
    exec_children(L, in->children, env, &kids);
    CsgNode *n = node_make(L, CSG_MATERIAL, &kids, in->span);
    nodes_fini(L, &kids);
    n->u.material = m;
    nodes_push(L, out, n);
}

/* Reads a colour argument (vector or string) into rgba; warns as OpenSCAD does.  A vector
 * fills [1, 1, 1, 1] from its first four elements, a non-number reading as 0; a number
 * outside 0...1 is reported as the single-precision float OpenSCAD keeps, to one decimal.
 * Returns false for a value that is neither. */
static bool color_arg(Lang *L, Value c, Span sp, double rgba[4])
{
    if (c.type == VAL_VEC) {
        const Vec *v = c.u.v;
        rgba[0] = rgba[1] = rgba[2] = rgba[3] = 1.0;
        for (size_t i = 0; i < v->count && i < 4; i++) {
            Value e = v->items[i];
            double x = e.type == VAL_NUM ? e.u.n : 0.0;
            rgba[i] = (double)(float)x;  /* OpenSCAD keeps colours as floats: 1e100 is inf */
            if (x < 0.0 || x > 1.0)
                warn(L, sp, "color() expects numbers between 0.0 and 1.0. Value of %.1f is "
                     "out of range", (double)(float)x);
        }
        return true;
    }
    if (c.type == VAL_STR) {
        if (color_parse(c.u.s->s, rgba))
            return true;
        warn(L, sp, "Unable to parse color \"%s\"\nPlease see "
             "https://en.wikipedia.org/wiki/Web_colors", c.u.s->s);
        rgba[0] = rgba[1] = rgba[2] = -1.0;
        rgba[3] = 1.0;
        return true;
    }
    return false;
}

static void m_color(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"c", "alpha", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgMaterial mat = {0};
    mat.is_color = true;
    mat.set = CSG_MAT_COLOR;
    mat.color[0] = mat.color[1] = mat.color[2] = -1.0;
    mat.color[3] = 1.0;
    if (a.given[0] && !color_arg(L, a.v[0], in->span, mat.color)) {
        mat.color[0] = mat.color[1] = mat.color[2] = -1.0;
        mat.color[3] = 1.0;
    }
    if (is_num(&a, 1))
        mat.color[3] = (double)(float)a.v[1].u.n;
    args_fini(L, &a);
    material_node(L, in, env, &mat, out);
}

/* material(color, ambient, diffuse, brilliance, phong, phong_size, specular, roughness,
 *          metallic, reflection) { ... } */
static void m_material(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"color", "ambient", "diffuse", "brilliance", "phong",
                                        "phong_size", "specular", "roughness", "metallic",
                                        "reflection", "alpha", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgMaterial mat = {0};
    mat.color[0] = mat.color[1] = mat.color[2] = -1.0;
    mat.color[3] = 1.0;
    if (a.given[0]) {
        if (color_arg(L, a.v[0], a.sp[0], mat.color))
            mat.set |= CSG_MAT_COLOR;
        else
            warn(L, a.sp[0], "material(color=...) expects a colour name or [r, g, b(, a)]");
    }
    if (is_num(&a, 10)) {
        mat.color[3] = a.v[10].u.n;
        mat.set |= CSG_MAT_COLOR;
    }
    double *fields[] = {NULL, &mat.ambient, &mat.diffuse, &mat.brilliance, &mat.phong,
                        &mat.phong_size, &mat.specular, &mat.roughness, &mat.metallic,
                        &mat.reflection};
    for (int k = 1; k <= 9; k++) {
        if (!a.given[k])
            continue;
        if (a.v[k].type == VAL_NUM && isfinite(a.v[k].u.n) && a.v[k].u.n >= 0.0) {
            *fields[k] = a.v[k].u.n;
            mat.set |= 1u << k;
            /* POV-Ray takes it too (an exponent of 0: the highlight everywhere), warning */
            if (k == 7 && a.v[k].u.n == 0.0)
                warn(L, a.sp[k], "material(roughness=0) spreads the specular highlight over "
                     "the whole lit side, and POV-Ray warns \"Zero roughness used\"; a small "
                     "roughness such as 0.001 makes the sharpest highlight");
        } else {
            warn(L, a.sp[k], "material(%s=...) expects a non-negative number", names[k]);
        }
    }
    args_fini(L, &a);
    material_node(L, in, env, &mat, out);
}

/* ---- booleans ---------------------------------------------------------------------------- */

/* union, difference, intersection, group: OpenSCAD does not even evaluate their
 * arguments. */
static void op_node(Lang *L, const Inst *in, Env *env, CsgKind k, NodeList *out)
{
    NodeList kids = {0};
    exec_children(L, in->children, env, &kids);
    nodes_push(L, out, node_make(L, k, &kids, in->span));
    nodes_fini(L, &kids);
}

static void m_union(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    op_node(L, in, env, CSG_UNION, out);
}
static void m_difference(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    op_node(L, in, env, CSG_DIFFERENCE, out);
}
static void m_intersection(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    op_node(L, in, env, CSG_INTERSECTION, out);
}
static void m_group(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    op_node(L, in, env, CSG_GROUP, out);
}
static void labelled(Lang *L, const Inst *in, Env *env, NodeList *out, const char *label)
{
    op_node(L, in, env, CSG_GROUP, out);
    out->items[out->count - 1]->u.label = label;
}
/* render(convexity = 1): a group that keeps its label, convexity an int as in OpenSCAD. */
static void m_render(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"convexity", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    double c = num_or(&a, 0, 1.0);
    args_fini(L, &a);
    char *label = csg_arena_alloc(&L->scene->arena, 48);
    if (!label)
        lang_oom(L, in->span);
    snprintf(label, 48, "render(convexity = %d)",
             c > -2147483649.0 && c < 2147483648.0 ? (int)c : INT_MIN);
    NodeList kids = {0};
    exec_children(L, in->children, env, &kids);
    CsgNode *n = node_make(L, CSG_GROUP, &kids, in->span);
    nodes_fini(L, &kids);
    n->u.label = label;
    nodes_push(L, out, n);
}
static void m_unsupported(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    warn(L, in->span, "%s() is not supported by qcsg: its children are used as a union",
         in->name->name);
    labelled(L, in, env, out, !strcmp(in->name->name, "hull") ? "hull()"
                              : !strcmp(in->name->name, "minkowski") ? "minkowski()" : NULL);
}
static void m_2d(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    (void)env;
    (void)out;
    warn(L, in->span, "%s() is 2D geometry, which qcsg does not support: ignored",
         in->name->name);
}

/* ---- quadric extensions ------------------------------------------------------------------ */

static void m_ellipsoid(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"r", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgNode *n = node_make(L, CSG_ELLIPSOID, NULL, in->span);
    double r[3] = {1, 1, 1};
    if (is_num(&a, 0))
        r[0] = r[1] = r[2] = a.v[0].u.n;
    else if (a.given[0] && !val_to_vec3(a.v[0], r, false))
        warn(L, a.sp[0], "ellipsoid(r=...) expects a number or [rx, ry, rz]");
    memcpy(n->u.ellipsoid.r, r, sizeof r);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

static bool bounded_arg(const Args *a, int k)
{
    return !a->given[k] || val_truthy(a->v[k]);
}

static void m_paraboloid(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"r", "h", "bounded", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgNode *n = node_make(L, CSG_PARABOLOID, NULL, in->span);
    n->u.paraboloid.r = ext_num(L, &a, 0, "paraboloid", names, 1.0);
    n->u.paraboloid.h = ext_num(L, &a, 1, "paraboloid", names, 1.0);
    n->u.paraboloid.bounded = bounded_arg(&a, 2);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

static void m_hyperboloid(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"r", "c", "h", "sheets", "center", "bounded", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgNode *n = node_make(L, CSG_HYPERBOLOID, NULL, in->span);
    n->u.hyperboloid.r = ext_num(L, &a, 0, "hyperboloid", names, 1.0);
    n->u.hyperboloid.c = ext_num(L, &a, 1, "hyperboloid", names, 1.0);
    n->u.hyperboloid.sheets = (int)ext_num(L, &a, 3, "hyperboloid", names, 1.0);
    if (n->u.hyperboloid.sheets != 1 && n->u.hyperboloid.sheets != 2) {
        warn(L, a.sp[3], "hyperboloid(sheets=...) must be 1 or 2; using 1");
        n->u.hyperboloid.sheets = 1;
    }
    n->u.hyperboloid.h =
        ext_num(L, &a, 2, "hyperboloid", names, n->u.hyperboloid.sheets == 1 ? 2.0 : 4.0);
    n->u.hyperboloid.center = !a.given[4] || val_truthy(a.v[4]);
    n->u.hyperboloid.bounded = bounded_arg(&a, 5);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

static void m_plane(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"n", "d", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgNode *n = node_make(L, CSG_PLANE, NULL, in->span);
    double v[3] = {0, 0, 1};
    if (a.given[0] && !val_to_vec3(a.v[0], v, false))
        warn(L, a.sp[0], "plane(n=...) expects a vector [x, y, z]");
    if (v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0) {
        warn(L, in->span, "plane(n=[0, 0, 0]) has no direction; using [0, 0, 1]");
        v[2] = 1.0;
    }
    memcpy(n->u.plane.n, v, sizeof v);
    n->u.plane.d = ext_num(L, &a, 1, "plane", names, 0.0);
    args_fini(L, &a);
    leaf(L, n, in, out);
}

static void m_quadric(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j",
                                        "coef", NULL};
    Args a;
    args_get(L, in, env, names, &a);
    CsgNode *n = node_make(L, CSG_QUADRIC, NULL, in->span);
    double *coef = csg_arena_alloc(&L->scene->arena, 10 * sizeof *coef);
    if (!coef)
        lang_oom(L, in->span);
    n->u.quadric.coef = coef;
    /* the ten as one vector: coef = [...], or the first argument ([...] alone, as cube([...])
     * takes its size) */
    int vec = a.given[10] ? 10 : a.given[0] && a.v[0].type == VAL_VEC ? 0 : -1;
    if (vec >= 0) {
        const Value c = a.v[vec];
        bool ok = c.type == VAL_VEC && c.u.v->count == 10;
        for (size_t i = 0; ok && i < 10; i++)
            ok = c.u.v->items[i].type == VAL_NUM;
        if (ok)
            for (size_t i = 0; i < 10; i++)
                coef[i] = c.u.v->items[i].u.n;
        else
            warn(L, a.sp[vec], "quadric(%s) expects a vector of 10 numbers",
                 vec == 10 ? "coef=..." : "[...]");
    } else {
        for (int i = 0; i < 10; i++)
            coef[i] = ext_num(L, &a, i, "quadric", names, 0.0);
    }
    bool any = false;
    for (int i = 0; i < 9; i++)
        any |= coef[i] != 0.0;
    if (!any)
        warn(L, in->span, "quadric() with every coefficient but J zero is not a surface");
    args_fini(L, &a);
    leaf(L, n, in, out);
}

/* ---- scene statements -------------------------------------------------------------------- */

static void vec3_arg(Lang *L, const Args *a, int k, const char *what, double out[3])
{
    if (a->given[k] && !val_to_vec3(a->v[k], out, false))
        warn(L, a->sp[k], "%s expects a vector [x, y, z]", what);
}

/* Are v[0..n) finite?  If not, a warning at sp that what falls back to its default. */
static bool finite_or_warn(Lang *L, Span sp, const char *what, const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) {
            warn(L, sp, "%s must be finite numbers; using the default", what);
            return false;
        }
    return true;
}

static void m_camera(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"eye", "center", "up", "fov", "projection", "height",
                                        NULL};
    (void)out;
    Args a;
    args_get(L, in, env, names, &a);
    CsgCamera c = {0};
    double eye[3] = {0, -10, 5}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    vec3_arg(L, &a, 0, "camera(eye=...)", eye);
    vec3_arg(L, &a, 1, "camera(center=...)", at);
    vec3_arg(L, &a, 2, "camera(up=...)", up);
    memcpy(c.eye, eye, sizeof eye);
    memcpy(c.look_at, at, sizeof at);
    memcpy(c.up, up, sizeof up);
    c.fov = num_or(&a, 3, 22.5);
    if (!(c.fov > 0 && c.fov < 180))  /* the renderer stops on it: here is its place */
        warn(L, a.sp[3], "camera(fov=...) must be between 0 and 180 degrees");
    c.kind = CSG_CAMERA_PERSPECTIVE;
    if (a.given[4]) {
        const char *p = a.v[4].type == VAL_STR ? a.v[4].u.s->s : "";
        if (!strcmp(p, "orthographic") || !strcmp(p, "o") || !strcmp(p, "ortho"))
            c.kind = CSG_CAMERA_ORTHOGRAPHIC;
        else if (strcmp(p, "perspective") && strcmp(p, "p"))
            warn(L, a.sp[4], "camera(projection=...) is \"perspective\" or \"orthographic\"");
    }
    if (c.kind == CSG_CAMERA_ORTHOGRAPHIC && a.given[5] &&
        !(is_num(&a, 5) && a.v[5].u.n > 0 && isfinite(a.v[5].u.n)))
        warn(L, a.sp[5], "camera(height=...) must be a positive number; the height follows "
             "from the distance and fov");
    if (c.kind == CSG_CAMERA_ORTHOGRAPHIC && is_num(&a, 5))
        c.fov = a.v[5].u.n;
    else if (c.kind == CSG_CAMERA_ORTHOGRAPHIC)
        c.fov = 0.0;
    if (eye[0] == at[0] && eye[1] == at[1] && eye[2] == at[2])
        warn(L, in->span, "camera eye and center are the same point");
    if (L->scene->has_camera)
        warn(L, in->span, "more than one camera: the last one is used");
    L->scene->camera = c;
    L->scene->has_camera = true;
    args_fini(L, &a);
}

static void m_light(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"position", "direction", "color", "shadowless",
                                        "fade_distance", "fade_power", NULL};
    (void)out;
    Args a;
    args_get(L, in, env, names, &a);
    CsgLight l = {0};
    l.kind = a.given[1] && !a.given[0] ? CSG_LIGHT_DIRECTIONAL : CSG_LIGHT_POINT;
    double p[3] = {0, 0, 100}, c[4] = {1, 1, 1, 1};
    int k = l.kind == CSG_LIGHT_POINT ? 0 : 1;
    vec3_arg(L, &a, k, "light(position/direction=...)", p);
    if (!finite_or_warn(L, a.sp[k], "light(position/direction=...)", p, 3))
        memcpy(p, (double[3]){0, 0, 100}, sizeof p);
    if (a.given[0] && a.given[1])
        warn(L, in->span, "light() takes position (a point light) or direction (a "
             "directional light), not both: using position");
    if (a.given[2] && !color_arg(L, a.v[2], a.sp[2], c))
        warn(L, a.sp[2], "light(color=...) expects a colour name or [r, g, b]");
    if (!finite_or_warn(L, a.sp[2], "light(color=...)", c, 3))
        c[0] = c[1] = c[2] = 1;
    memcpy(l.position, p, sizeof p);
    memcpy(l.color, c, sizeof l.color);
    l.shadowless = a.given[3] && val_truthy(a.v[3]);
    l.fade_distance = num_or(&a, 4, 0.0);
    l.fade_power = num_or(&a, 5, 0.0);
    l.line = in->span.line;
    l.col = in->span.col;
    l.file = in->span.file;
    if (!finite_or_warn(L, a.sp[4], "light(fade_distance=...)", &l.fade_distance, 1))
        l.fade_distance = 0;
    if (!finite_or_warn(L, a.sp[5], "light(fade_power=...)", &l.fade_power, 1))
        l.fade_power = 0;
    CsgScene *s = L->scene;
    CsgLight *nl = csg_arena_alloc(&s->arena, (s->nlights + 1) * sizeof *nl);
    if (!nl)
        lang_oom(L, in->span);
    if (s->nlights)
        memcpy(nl, s->lights, s->nlights * sizeof *nl);
    nl[s->nlights++] = l;
    s->lights = nl;
    args_fini(L, &a);
}

static void m_background(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    static const char *const names[] = {"color", NULL};
    (void)out;
    Args a;
    args_get(L, in, env, names, &a);
    double c[4] = {0, 0, 0, 1};
    if (!color_arg(L, a.v[0], in->span, c))
        warn(L, in->span, "background() expects a colour name or [r, g, b]");
    if (!finite_or_warn(L, in->span, "background()", c, 3))
        c[0] = c[1] = c[2] = 0;
    memcpy(L->scene->background, c, sizeof L->scene->background);
    L->scene->has_background = true;
    args_fini(L, &a);
}

/* ---- dispatch ---------------------------------------------------------------------------- */

typedef void (*ModuleFn)(Lang *L, const Inst *in, Env *env, NodeList *out);
static const struct { const char *name; ModuleFn fn; } builtins[] = {
    {"cube", m_cube}, {"sphere", m_sphere}, {"cylinder", m_cylinder},
    {"polyhedron", m_polyhedron}, {"translate", m_translate}, {"rotate", m_rotate},
    {"scale", m_scale}, {"mirror", m_mirror}, {"multmatrix", m_multmatrix},
    {"resize", m_resize}, {"color", m_color}, {"union", m_union},
    {"difference", m_difference}, {"intersection", m_intersection}, {"group", m_group},
    {"render", m_render}, {"hull", m_unsupported}, {"minkowski", m_unsupported},
    {"linear_extrude", m_unsupported}, {"rotate_extrude", m_unsupported},
    {"offset", m_unsupported}, {"projection", m_unsupported},
    {"circle", m_2d}, {"square", m_2d}, {"polygon", m_2d}, {"text", m_2d},
    {"import", m_import}, {"surface", m_2d}, {"polygon3d", m_polygon3d},
    {"ellipsoid", m_ellipsoid}, {"cone", m_cone}, {"paraboloid", m_paraboloid},
    {"hyperboloid", m_hyperboloid}, {"plane", m_plane}, {"quadric", m_quadric},
    {"material", m_material}, {"camera", m_camera}, {"light", m_light},
    {"background", m_background},
};

bool module_builtin(Lang *L, const Inst *in, Env *env, NodeList *out)
{
    const char *name = in->name->name;
    for (size_t i = 0; i < sizeof builtins / sizeof builtins[0]; i++)
        if (!strcmp(builtins[i].name, name)) {
            builtins[i].fn(L, in, env, out);
            return true;
        }
    return false;
}
