/* dump.c - the evaluated scene tree in OpenSCAD's .csg format: one node per line, a tab per
 * level, numbers as OpenSCAD writes them there, so `openscad` can read the file back.  qcsg's
 * extensions (quadrics, material) are written in qcsg's own syntax. */
#include "lang.h"

#include <limits.h>
#include <inttypes.h>
#include <stdio.h>

/* Numbers are written in two ways, as OpenSCAD 2021.01 does: the parameters of primitives,
 * colours and resize with C++ stream output at its default precision, that is printf's %g
 * (1e+06, 1e-05, -0, -nan, ties to even), and matrices and polyhedron points in the echo
 * format (lang_format_number: 1e+6, 0.00001). */
static void num(FILE *f, double x)
{
    fprintf(f, "%g", x);
}

static void vec(FILE *f, const double *v, int n, const char *sep)
{
    fputc('[', f);
    for (int i = 0; i < n; i++) {
        if (i)
            fputs(sep, f);
        num(f, v[i]);
    }
    fputc(']', f);
}

/* A vector in the echo format. */
static void vec_echo(FILE *f, const double *v, int n)
{
    char b[40];
    fputc('[', f);
    for (int i = 0; i < n; i++)
        fprintf(f, "%s%s", i ? ", " : "", lang_format_number(v[i], b));
    fputc(']', f);
}

static void frag(FILE *f, const CsgFrag *fr)
{
    fputs("$fn = ", f);
    num(f, fr->fn);
    fputs(", $fa = ", f);
    num(f, fr->fa);
    fputs(", $fs = ", f);
    num(f, fr->fs);
    fputs(", ", f);
}

/* A string in double quotes, with its quotes and backslashes escaped. */
static void quoted(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

/* The faces (or a polygon's paths) as lists of point indices. */
static void faces(FILE *f, const CsgNode *n)
{
    fputc('[', f);
    for (size_t i = 0; i < n->u.poly.nfaces; i++) {
        if (i)
            fputs(", ", f);
        fputc('[', f);
        for (uint32_t k = n->u.poly.face_start[i]; k < n->u.poly.face_start[i + 1]; k++)
            fprintf(f, "%s%u", k > n->u.poly.face_start[i] ? ", " : "",
                    (unsigned)n->u.poly.indices[k]);
        fputc(']', f);
    }
    fputc(']', f);
}

static void points(FILE *f, const double *p, size_t count)
{
    fputc('[', f);
    for (size_t i = 0; i < count; i++) {
        if (i)
            fputs(", ", f);
        vec_echo(f, p + 3 * i, 3);
    }
    fputc(']', f);
}

static int convexity(double c);

/* polyhedron() as OpenSCAD writes it; import() likewise (the file as written, its time
 * stamp); polygon3d() in qcsg's syntax.  qcsg's shading arguments follow when given. */
static void polyhedron(FILE *f, const CsgNode *n)
{
    const CsgImport *im = n->u.poly.import;
    if (n->u.poly.polygon) {
        fputs("polygon3d(points = ", f);
        points(f, n->u.poly.points, n->u.poly.npoints);
        fputs(", paths = ", f);
        faces(f, n);
        fprintf(f, ", rule = \"%s\")",
                n->u.poly.rule == CSG_RULE_NONZERO ? "nonzero" : "evenodd");
        return;
    }
    if (im) {
        fputs("import(file = ", f);
        quoted(f, im->file);
        fputs(", layer = ", f);
        quoted(f, im->layer);
        fputs(", origin = ", f);
        vec(f, im->origin, 2, ", ");
        fputs(", scale = ", f);
        num(f, im->scale);
        fprintf(f, ", convexity = %d, ", convexity(n->u.poly.convexity));
        frag(f, &im->frag);
        fprintf(f, "timestamp = %lld", (long long)im->timestamp);
    } else {
        fputs("polyhedron(points = ", f);
        points(f, n->u.poly.points, n->u.poly.npoints);
        fputs(", faces = ", f);
        faces(f, n);
        fprintf(f, ", convexity = %d", convexity(n->u.poly.convexity));
    }
    if (n->u.poly.normals && !im) {
        fputs(", normals = ", f);
        points(f, n->u.poly.normals, n->u.poly.npoints);
    }
    if (n->u.poly.crease > 0) {
        fputs(", crease_angle = ", f);
        num(f, n->u.poly.crease);
    }
    fputc(')', f);
}

static void material(FILE *f, const CsgMaterial *m)
{
    if (m->is_color) {
        fputs("color(", f);
        vec(f, m->color, 4, ", ");
        fputc(')', f);
        return;
    }
    static const char *const names[] = {"color", "ambient", "diffuse", "brilliance", "phong",
                                        "phong_size", "specular", "roughness", "metallic",
                                        "reflection"};
    const double *vals[] = {NULL, &m->ambient, &m->diffuse, &m->brilliance, &m->phong,
                            &m->phong_size, &m->specular, &m->roughness, &m->metallic,
                            &m->reflection};
    fputs("material(", f);
    bool first = true;
    for (int k = 0; k < 10; k++) {
        if (!(m->set & (1u << k)))
            continue;
        fprintf(f, "%s%s = ", first ? "" : ", ", names[k]);
        if (k == 0)
            vec(f, m->color, 4, ", ");
        else
            num(f, *vals[k]);
        first = false;
    }
    fputc(')', f);
}

/* A convexity as OpenSCAD keeps it: an int. */
static int convexity(double c)
{
    return c > -2147483649.0 && c < 2147483648.0 ? (int)c : INT_MIN;
}

static void head(FILE *f, const CsgNode *n)
{
    switch (n->kind) {
    case CSG_TRANSFORM:
        fputs("multmatrix([", f);
        for (int i = 0; i < 4; i++) {
            if (i)
                fputs(", ", f);
            vec_echo(f, n->u.matrix->m[i], 4);
        }
        fputs("])", f);
        break;
    case CSG_MATERIAL:
        material(f, n->u.material);
        break;
    case CSG_RESIZE:
        fputs("resize(newsize = ", f);
        vec(f, n->u.resize.size, 3, ",");
        fputs(", auto = ", f);
        vec(f, n->u.resize.autosz, 3, ",");
        fprintf(f, ", convexity = %" PRIu32 ")", n->u.resize.convexity);
        break;
    case CSG_CUBE:
        fputs("cube(size = ", f);
        vec(f, n->u.cube.size, 3, ", ");
        fprintf(f, ", center = %s)", n->u.cube.center ? "true" : "false");
        break;
    case CSG_SPHERE:
        fputs("sphere(", f);
        frag(f, &n->u.sphere.frag);
        fputs("r = ", f);
        num(f, n->u.sphere.r);
        fputc(')', f);
        break;
    case CSG_CYLINDER:
        fputs("cylinder(", f);
        frag(f, &n->u.cylinder.frag);
        fputs("h = ", f);
        num(f, n->u.cylinder.h);
        fputs(", r1 = ", f);
        num(f, n->u.cylinder.r1);
        fputs(", r2 = ", f);
        num(f, n->u.cylinder.r2);
        fprintf(f, ", center = %s%s)", n->u.cylinder.center ? "true" : "false",
                n->u.cylinder.open ? ", open = true" : "");
        break;
    case CSG_POLYHEDRON:
        polyhedron(f, n);
        break;
    case CSG_ELLIPSOID:
        fputs("ellipsoid(r = ", f);
        vec(f, n->u.ellipsoid.r, 3, ", ");
        fputc(')', f);
        break;
    case CSG_PARABOLOID:
        fputs("paraboloid(r = ", f);
        num(f, n->u.paraboloid.r);
        fputs(", h = ", f);
        num(f, n->u.paraboloid.h);
        fprintf(f, ", bounded = %s)", n->u.paraboloid.bounded ? "true" : "false");
        break;
    case CSG_HYPERBOLOID:
        fputs("hyperboloid(r = ", f);
        num(f, n->u.hyperboloid.r);
        fputs(", c = ", f);
        num(f, n->u.hyperboloid.c);
        fputs(", h = ", f);
        num(f, n->u.hyperboloid.h);
        fprintf(f, ", sheets = %d, center = %s, bounded = %s)", n->u.hyperboloid.sheets,
                n->u.hyperboloid.center ? "true" : "false",
                n->u.hyperboloid.bounded ? "true" : "false");
        break;
    case CSG_PLANE:
        fputs("plane(n = ", f);
        vec(f, n->u.plane.n, 3, ", ");
        fputs(", d = ", f);
        num(f, n->u.plane.d);
        fputc(')', f);
        break;
    case CSG_QUADRIC:
        fputs("quadric(coef = ", f);
        vec(f, n->u.quadric.coef, 10, ", ");
        fputc(')', f);
        break;
    case CSG_GROUP:
        fputs(n->u.label ? n->u.label : "group()", f);
        break;
    default:
        fprintf(f, "%s()", csg_kind_name(n->kind));
        break;
    }
}

/* Writes n at depth d.  Deep trees are written with an explicit stack, so a model nested a
 * million levels deep cannot overflow the C stack. */
/* A line's indent: a tab per level, as OpenSCAD writes it, up to DUMP_INDENT_MAX tabs.
 * Deeper lines stay at that column, or a chain nested N deep would write N^2 / 2 tabs (15 GB
 * for the 100,000 levels a scene may nest).  OpenSCAD 2021.01 cannot evaluate a tree even
 * 9,000 levels deep (tests: recursion through a module, if and difference), so every tree it
 * can write is written the same. */
enum { DUMP_INDENT_MAX = 10000 };
static void indent(FILE *f, size_t depth)
{
    for (size_t i = 0; i < depth && i < DUMP_INDENT_MAX; i++)
        fputc('\t', f);
}

static void dump_tree(FILE *f, const CsgNode *root)
{
    typedef struct { const CsgNode *n; size_t next; } Item;
    size_t cap = 64, top = 0;
    Item *st = csg_mem_realloc(NULL, NULL, 0, cap * sizeof *st);
    if (!st)
        return;
    st[top++] = (Item){root, 0};
    while (top) {
        Item *it = &st[top - 1];
        const CsgNode *n = it->n;
        size_t depth = top - 1;
        if (it->next == 0) {
            if (n->flags & CSG_FLAG_BACKGROUND)  /* OpenSCAD's order: % before # */
                fputc('%', f);
            if (n->flags & CSG_FLAG_HIGHLIGHT)
                fputc('#', f);
            indent(f, depth);
            head(f, n);
            if (!n->count) {
                fputs(";\n", f);
                top--;
                continue;
            }
            fputs(" {\n", f);
        }
        if (it->next < n->count) {
            const CsgNode *c = n->children[it->next++];
            if (top == cap) {
                Item *ns = csg_mem_realloc(NULL, st, cap * sizeof *st, cap * 2 * sizeof *st);
                if (!ns)
                    break;
                st = ns;
                cap *= 2;
            }
            st[top++] = (Item){c, 0};
            continue;
        }
        indent(f, depth);
        fputs("}\n", f);
        top--;
    }
    csg_mem_free(NULL, st, cap * sizeof *st);
}

/* qcsg's scene statements, after the tree, in the language's own syntax: a dump read back
 * with qcsg gives the same scene.  OpenSCAD knows none of them, and a script without them
 * dumps exactly as OpenSCAD's tree. */
static void scene_statements(const CsgScene *s, FILE *f)
{
    if (s->has_camera) {
        const CsgCamera *c = &s->camera;
        bool ortho = c->kind == CSG_CAMERA_ORTHOGRAPHIC;
        fputs("camera(eye = ", f);
        vec(f, c->eye, 3, ", ");
        fputs(", center = ", f);
        vec(f, c->look_at, 3, ", ");
        fputs(", up = ", f);
        vec(f, c->up, 3, ", ");
        fprintf(f, ", projection = \"%s\", %s = ", ortho ? "orthographic" : "perspective",
                ortho ? "height" : "fov");
        num(f, c->fov);
        fputs(");\n", f);
    }
    for (size_t i = 0; i < s->nlights; i++) {
        const CsgLight *l = &s->lights[i];
        fprintf(f, "light(%s = ", l->kind == CSG_LIGHT_POINT ? "position" : "direction");
        vec(f, l->position, 3, ", ");
        fputs(", color = ", f);
        vec(f, l->color, 3, ", ");
        fprintf(f, ", shadowless = %s, fade_distance = ", l->shadowless ? "true" : "false");
        num(f, l->fade_distance);
        fputs(", fade_power = ", f);
        num(f, l->fade_power);
        fputs(");\n", f);
    }
    if (s->has_background) {
        fputs("background(", f);
        vec(f, s->background, 3, ", ");
        fputs(");\n", f);
    }
}

int lang_scene_dump(const CsgScene *s, FILE *f)
{
    for (size_t i = 0; i < s->count; i++)
        dump_tree(f, s->roots[i]);
    scene_statements(s, f);
    fputc('\n', f);  /* OpenSCAD ends the file with an empty line */
    return ferror(f) ? -1 : 0;
}
