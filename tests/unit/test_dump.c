/* test_dump.c - unit tests of lang_scene_dump, the evaluated tree in OpenSCAD's .csg format.
 *
 * Every expected text below came from OpenSCAD 2021.01 (/usr/bin/openscad, Debian 2021.01-6):
 * the script shown beside it was saved to x.scad and run as `openscad -o x.csg x.scad`, and
 * the file's bytes copied here (tabs as \t).  Nothing here was written from qcsg's output.
 * Scenes with qcsg's extensions, which OpenSCAD cannot produce, are checked by re-reading
 * the dump instead (a dump must evaluate back to the same dump). */
#include "lang.h"

#include <criterion/criterion.h>
#include <criterion/parameterized.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Evaluates script (which must succeed) and returns its dump, malloc'd. */
static char *dump_of(const char *script, CsgMem *mem)
{
    LangOptions o = {0};
    CsgScene *s = NULL;
    int rc = lang_run_string("x.scad", script, strlen(script), &o, mem, &s);
    cr_assert_eq(rc, LANG_OK, "the script failed (%d): %s", rc, script);
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    cr_assert_not_null(f);
    cr_expect_eq(lang_scene_dump(s, f), 0);
    cr_assert_eq(fclose(f), 0);
    csg_scene_free(s);
    cr_expect_eq(strlen(text), len, "the dump contains a NUL byte");
    return text;
}

static void expect_dump(const char *script, const char *openscad)
{
    CsgMem mem = {0};
    char *got = dump_of(script, &mem);
    cr_expect_str_eq(got, openscad, "script: %s\n--- qcsg:\n%s--- OpenSCAD:\n%s", script, got,
                     openscad);
    cr_expect_eq(mem.used, 0);
    free(got);
}

typedef struct DumpCase {
    const char *name;
    const char *script;
    const char *openscad;  /* `openscad -o x.csg` of script */
} DumpCase;

static const DumpCase cases[] = {
    {"cube",
     "cube(2);\n",
     "cube(size = [2, 2, 2], center = false);\n"
     "\n"},
    {"cube_centred_vector",
     "cube([1, 2.5, 1/3], center = true);\n",
     "cube(size = [1, 2.5, 0.333333], center = true);\n"
     "\n"},
    {"translate_sphere",
     "translate([1,2,3]) sphere(r=5);\n",
     "multmatrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]) {\n"
     "\tsphere($fn = 0, $fa = 12, $fs = 2, r = 5);\n"
     "}\n"
     "\n"},
    {"sphere_fragments",
     "sphere(d = 3, $fn = 12); sphere(1, $fa = 5, $fs = 0.5);\n",
     "sphere($fn = 12, $fa = 12, $fs = 2, r = 1.5);\n"
     "sphere($fn = 0, $fa = 5, $fs = 0.5, r = 1);\n"
     "\n"},
    {"difference",
     "difference() { cube(10, center=true); cylinder(h=12, r=3, center=true, "
     "$fn=12); }\n",
     "difference() {\n"
     "\tcube(size = [10, 10, 10], center = true);\n"
     "\tcylinder($fn = 12, $fa = 12, $fs = 2, h = 12, r1 = 3, r2 = 3, center = true);\n"
     "}\n"
     "\n"},
    {"color_rotate",
     "color(\"red\") rotate([30,45,60]) cube([1,2,3]);\n",
     "color([1, 0, 0, 1]) {\n"
     "\tmultmatrix([[0.353553, -0.573223, 0.739199, 0], [0.612372, 0.739199, "
     "0.28033, 0], [-0.707107, 0.353553, 0.612372, 0], [0, 0, 0, 1]]) {\n"
     "\t\tcube(size = [1, 2, 3], center = false);\n"
     "\t}\n"
     "}\n"
     "\n"},
    {"for_loop",
     "for (i=[0:2]) translate([i,0,0]) sphere(1);\n",
     "group() {\n"
     "\tmultmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
     "\t\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n"
     "\t}\n"
     "\tmultmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
     "\t\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n"
     "\t}\n"
     "\tmultmatrix([[1, 0, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
     "\t\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n"
     "\t}\n"
     "}\n"
     "\n"},
    {"modifiers",
     "#cube(1); %sphere(2); *cylinder();\n",
     "#cube(size = [1, 1, 1], center = false);\n"
     "%sphere($fn = 0, $fa = 12, $fs = 2, r = 2);\n"
     "\n"},
    {"module_children",
     "module m() { children(); } m() { cube(1); sphere(1); }\n",
     "group() {\n"
     "\tgroup() {\n"
     "\t\tcube(size = [1, 1, 1], center = false);\n"
     "\t\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n"
     "\t}\n"
     "}\n"
     "\n"},
    {"empty",
     "x = 1;\n",
     "\n"},
    {"booleans",
     "intersection() { union() { cube(1); scale([2,1,0.5]) sphere(1); "
     "} mirror([1,0,0]) cylinder(10, 2); }\n",
     "intersection() {\n"
     "\tunion() {\n"
     "\t\tcube(size = [1, 1, 1], center = false);\n"
     "\t\tmultmatrix([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0.5, 0], [0, 0, 0, 1]]) {\n"
     "\t\t\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n"
     "\t\t}\n"
     "\t}\n"
     "\tmultmatrix([[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
     "\t\tcylinder($fn = 0, $fa = 12, $fs = 2, h = 10, r1 = 2, r2 = 1, "
     "center = false);\n"
     "\t}\n"
     "}\n"
     "\n"},
    {"polyhedron",
     "polyhedron(points=[[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "
     "faces=[[0,1,2],[0,3,1],[0,2,3],[1,3,2]]);\n",
     "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], "
     "faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], convexity = 1);\n"
     "\n"},
    {"resize_render_multmatrix",
     "resize([5,5,5]) cube(1); render() cube(1); "
     "multmatrix([[1,0,0,1],[0,2,0,2],[0,0,1,3]]) cube(1);\n",
     "resize(newsize = [5,5,5], auto = [0,0,0], convexity = 0) {\n"
     "\tcube(size = [1, 1, 1], center = false);\n"
     "}\n"
     "render(convexity = 1) {\n"
     "\tcube(size = [1, 1, 1], center = false);\n"
     "}\n"
     "multmatrix([[1, 0, 0, 1], [0, 2, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]) {\n"
     "\tcube(size = [1, 1, 1], center = false);\n"
     "}\n"
     "\n"},
    {"nested_colour",
     "color([0.2,0.4,0.6,0.5]) { translate([0,0,1e-7]) cube(1/3); "
     "rotate(90) cube(1e5); }\n",
     "color([0.2, 0.4, 0.6, 0.5]) {\n"
     "\tmultmatrix([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 1e-7], [0, 0, 0, 1]]) {\n"
     "\t\tcube(size = [0.333333, 0.333333, 0.333333], center = false);\n"
     "\t}\n"
     "\tmultmatrix([[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
     "\t\tcube(size = [100000, 100000, 100000], center = false);\n"
     "\t}\n"
     "}\n"
     "\n"},
    {"root_modifier",
     "cube(5); !sphere(3); cylinder();\n",
     "sphere($fn = 0, $fa = 12, $fs = 2, r = 3);\n"
     "\n"},
    {"intersection_for",
     "intersection_for(i=[1,2]) sphere(i);\n",
     "intersection() {\n"
     "\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n"
     "\tsphere($fn = 0, $fa = 12, $fs = 2, r = 2);\n"
     "}\n"
     "\n"},
    {"if_let",
     "if (true) let (a = 2) cube(a); else sphere(1); if (2 > 1) sphere(2); "
     "else cube(1);\n",
     "group() {\n"
     "\tgroup() {\n"
     "\t\tcube(size = [2, 2, 2], center = false);\n"
     "\t}\n"
     "}\n"
     "group() {\n"
     "\tsphere($fn = 0, $fa = 12, $fs = 2, r = 2);\n"
     "}\n"
     "\n"},
    {"cylinder_forms",
     "cylinder(h = 4, d1 = 2, d2 = 0); cylinder(r = 2, h = 3, center = true);\n",
     "cylinder($fn = 0, $fa = 12, $fs = 2, h = 4, r1 = 1, r2 = 0, center = false);\n"
     "cylinder($fn = 0, $fa = 12, $fs = 2, h = 3, r1 = 2, r2 = 2, center = true);\n"
     "\n"},
    {"colours",
     "color(\"orange\") cube(1); color(\"#123456\", 0.3) cube(1); color([1, 0, "
     "0]) sphere(1);\n",
     "color([1, 0.647059, 0, 1]) {\n"
     "\tcube(size = [1, 1, 1], center = false);\n"
     "}\n"
     "color([0.0705882, 0.203922, 0.337255, 0.3]) {\n"
     "\tcube(size = [1, 1, 1], center = false);\n"
     "}\n"
     "color([1, 0, 0, 1]) {\n"
     "\tsphere($fn = 0, $fa = 12, $fs = 2, r = 1);\n"
     "}\n"
     "\n"},
    {"highlight_in_tree",
     "difference() { cube(4); #translate([1, 1, -1]) cylinder(r = 1, h = 6); }\n",
     "difference() {\n"
     "\tcube(size = [4, 4, 4], center = false);\n"
     "#\tmultmatrix([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, -1], [0, 0, 0, 1]]) {\n"
     "\t\tcylinder($fn = 0, $fa = 12, $fs = 2, h = 6, r1 = 1, r2 = 1, center = false);\n"
     "\t}\n"
     "}\n"
     "\n"},
    {"transform_chain",
     "translate([1, 0, 0]) rotate([0, 0, 45]) scale(2) cube(1);\n",
     "multmatrix([[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
     "\tmultmatrix([[0.707107, -0.707107, 0, 0], [0.707107, 0.707107, 0, 0], "
     "[0, 0, 1, 0], [0, 0, 0, 1]]) {\n"
     "\t\tmultmatrix([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]) {\n"
     "\t\t\tcube(size = [1, 1, 1], center = false);\n"
     "\t\t}\n"
     "\t}\n"
     "}\n"
     "\n"},
    {"multmatrix_exponents",
     "translate([1e-7, 2e21, -3e-300]) cube(1); translate([0.00001, 1e7, "
     "123456]) cube(1);\n",
     "multmatrix([[1, 0, 0, 1e-7], [0, 1, 0, 2e+21], [0, 0, 1, -3e-300], [0, "
     "0, 0, 1]]) {\n"
     "\tcube(size = [1, 1, 1], center = false);\n"
     "}\n"
     "multmatrix([[1, 0, 0, 0.00001], [0, 1, 0, 1e+7], [0, 0, 1, 123456], [0, "
     "0, 0, 1]]) {\n"
     "\tcube(size = [1, 1, 1], center = false);\n"
     "}\n"
     "\n"},
    {"polyhedron_exponents",
     "polyhedron(points=[[1e-5,0,0],[1e7,0,0],[0,1234567,0],[0,0,1]], "
     "faces=[[0,1,2],[0,3,1],[0,2,3],[1,3,2]]);\n",
     "polyhedron(points = [[0.00001, 0, 0], [1e+7, 0, 0], [0, 1.23457e+6, 0], "
     "[0, 0, 1]], faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], "
     "convexity = 1);\n"
     "\n"},
};

/* Criterion hands each parameter to a freshly started worker process, where the addresses of
 * static data may differ (PIE), so the parameter is an index into cases, not a pointer. */
ParameterizedTestParameters(dump, matches_openscad)
{
    static size_t index[sizeof cases / sizeof *cases];
    for (size_t i = 0; i < sizeof index / sizeof *index; i++)
        index[i] = i;
    return cr_make_param_array(size_t, index, sizeof index / sizeof *index);
}

ParameterizedTest(size_t *i, dump, matches_openscad)
{
    const DumpCase *c = &cases[*i];
    cr_log_info("case %s", c->name);
    expect_dump(c->script, c->openscad);
}

/* The same tree built by hand with csg.h, without the language, against OpenSCAD's dump of
 *   union() { #cube([1,2,3], center=true); translate([1,2,3]) sphere(5); }
 *   cylinder(h=2, r1=1, r2=0.5, $fn=8); color([0.25, 0.5, 0.75, 1]) difference(); */
static CsgNode *node(CsgScene *s, CsgKind k, size_t nchildren)
{
    CsgNode *n = csg_node_new(s, k);
    cr_assert_not_null(n);
    if (nchildren) {
        n->children = csg_arena_alloc(&s->arena, nchildren * sizeof *n->children);
        cr_assert_not_null(n->children);
        n->count = nchildren;
    }
    return n;
}

static const CsgFrag default_frag = {0, 12, 2};

Test(dump, hand_built_scene_matches_openscad)
{
    CsgMem mem = {0};
    CsgScene *s = csg_scene_new(&mem);
    cr_assert_not_null(s);
    CsgNode *u = node(s, CSG_UNION, 2);
    CsgNode *c = node(s, CSG_CUBE, 0);
    c->flags = CSG_FLAG_HIGHLIGHT;
    c->u.cube.size[0] = 1;
    c->u.cube.size[1] = 2;
    c->u.cube.size[2] = 3;
    c->u.cube.center = true;
    CsgNode *t = node(s, CSG_TRANSFORM, 1);
    CsgMat4 *m = csg_arena_alloc(&s->arena, sizeof *m);
    cr_assert_not_null(m);
    csg_mat4_identity(m);
    m->m[0][3] = 1;
    m->m[1][3] = 2;
    m->m[2][3] = 3;
    t->u.matrix = m;
    CsgNode *sp = node(s, CSG_SPHERE, 0);
    sp->u.sphere.r = 5;
    sp->u.sphere.frag = default_frag;
    t->children[0] = sp;
    u->children[0] = c;
    u->children[1] = t;
    CsgNode *cy = node(s, CSG_CYLINDER, 0);
    cy->u.cylinder.h = 2;
    cy->u.cylinder.r1 = 1;
    cy->u.cylinder.r2 = 0.5;
    cy->u.cylinder.frag = (CsgFrag){8, 12, 2};
    CsgNode *col = node(s, CSG_MATERIAL, 1);
    CsgMaterial *mat = csg_arena_alloc(&s->arena, sizeof *mat);
    cr_assert_not_null(mat);
    *mat = (CsgMaterial){.set = CSG_MAT_COLOR, .color = {0.25, 0.5, 0.75, 1}, .is_color = true};
    col->u.material = mat;
    col->children[0] = node(s, CSG_DIFFERENCE, 0);
    s->roots = csg_arena_alloc(&s->arena, 3 * sizeof *s->roots);
    cr_assert_not_null(s->roots);
    s->roots[0] = u;
    s->roots[1] = cy;
    s->roots[2] = col;
    s->count = 3;

    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    cr_assert_not_null(f);
    cr_expect_eq(lang_scene_dump(s, f), 0);
    fclose(f);
    cr_expect_str_eq(text,
     "union() {\n"
     "#\tcube(size = [1, 2, 3], center = true);\n"
     "\tmultmatrix([[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]) {\n"
     "\t\tsphere($fn = 0, $fa = 12, $fs = 2, r = 5);\n"
     "\t}\n"
     "}\n"
     "cylinder($fn = 8, $fa = 12, $fs = 2, h = 2, r1 = 1, r2 = 0.5, center = false);\n"
     "color([0.25, 0.5, 0.75, 1]) {\n"
     "\tdifference();\n"
     "}\n"
     "\n");
    free(text);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

/* A tree deeper than the dump's initial stack (64) and than any sane C recursion budget
 * per level: nested groups around one cube, each level one tab deeper. */
Test(dump, deep_tree)
{
    enum { DEPTH = 3000 };
    CsgMem mem = {0};
    CsgScene *s = csg_scene_new(&mem);
    cr_assert_not_null(s);
    CsgNode *leaf = node(s, CSG_CUBE, 0);
    leaf->u.cube.size[0] = leaf->u.cube.size[1] = leaf->u.cube.size[2] = 1;
    CsgNode *top = leaf;
    for (int i = 0; i < DEPTH; i++) {
        CsgNode *g = node(s, CSG_GROUP, 1);
        g->children[0] = top;
        top = g;
    }
    s->roots = csg_arena_alloc(&s->arena, sizeof *s->roots);
    cr_assert_not_null(s->roots);
    s->roots[0] = top;
    s->count = 1;

    FILE *f = tmpfile();
    cr_assert_not_null(f);
    cr_assert_eq(lang_scene_dump(s, f), 0);
    rewind(f);
    size_t lines = 0, maxtabs = 0;
    char *line = NULL;
    size_t cap = 0;
    ssize_t n;
    while ((n = getline(&line, &cap, f)) > 0) {
        size_t tabs = strspn(line, "\t");
        const char *rest = line + tabs;
        if (lines < DEPTH) {
            cr_assert_eq(tabs, lines, "line %zu", lines);
            cr_assert_str_eq(rest, "group() {\n", "line %zu", lines);
        } else if (lines == DEPTH) {
            cr_assert_str_eq(rest, "cube(size = [1, 1, 1], center = false);\n");
        } else if (lines <= 2 * (size_t)DEPTH) {
            cr_assert_eq(tabs, 2 * (size_t)DEPTH - lines, "line %zu", lines);
            cr_assert_str_eq(rest, "}\n", "line %zu", lines);
        } else {
            cr_assert_str_eq(line, "\n", "the file ends with an empty line");
        }
        if (tabs > maxtabs)
            maxtabs = tabs;
        lines++;
    }
    free(line);
    fclose(f);
    cr_expect_eq(lines, 2 * (size_t)DEPTH + 2);
    cr_expect_eq(maxtabs, DEPTH);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

Test(dump, empty_scene_is_one_newline)
{
    CsgMem mem = {0};
    CsgScene *s = csg_scene_new(&mem);
    cr_assert_not_null(s);
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    cr_assert_not_null(f);
    cr_expect_eq(lang_scene_dump(s, f), 0);
    fclose(f);
    cr_expect_str_eq(text, "\n");
    free(text);
    csg_scene_free(s);
}

Test(dump, write_errors_are_reported)
{
    CsgMem mem = {0};
    LangOptions o = {0};
    CsgScene *s = NULL;
    const char *script = "for (i = [0:200]) translate([i, 0, 0]) sphere(i + 1);\n";
    cr_assert_eq(lang_run_string("x.scad", script, strlen(script), &o, &mem, &s), LANG_OK);
    FILE *f = fopen("/dev/full", "w");
    cr_assert_not_null(f, "no /dev/full");
    setvbuf(f, NULL, _IONBF, 0);
    cr_expect_eq(lang_scene_dump(s, f), -1, "unbuffered: the first write fails");
    fclose(f);
    f = fopen("/dev/full", "w");
    cr_assert_not_null(f);
    cr_expect_eq(lang_scene_dump(s, f), -1, "buffered: the dump is larger than the buffer");
    fclose(f);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

/* qcsg's extensions are written in qcsg's syntax, so a dump is itself a script that
 * evaluates to the same tree: dump(run(dump(run(x)))) == dump(run(x)).  The scripts of the
 * OpenSCAD cases must round-trip too. */
static void expect_round_trip(const char *script)
{
    CsgMem mem = {0};
    char *once = dump_of(script, &mem);
    char *twice = dump_of(once, &mem);
    cr_expect_str_eq(twice, once, "script: %s", script);
    free(once);
    free(twice);
    cr_expect_eq(mem.used, 0);
}

Test(dump, extensions_round_trip)
{
    const char *script =
        "ellipsoid([1, 2, 3]);\n"
        "paraboloid(r = 2, h = 3, bounded = false);\n"
        "hyperboloid(r = 1, c = 2, h = 4, sheets = 2);\n"
        "hyperboloid(r = 0.5, c = 1, center = false);\n"
        "plane([0, 0.6, 0.8], 2);\n"
        "quadric(coef = [1, 1, 1, 0, 0, 0, 0, 0, 0, -1]);\n"
        "material(color = [1, 0, 0], phong = 0.5, reflection = 0.2) ellipsoid(1);\n"
        "material(ambient = 0.1, diffuse = 0.7, specular = 0.3, roughness = 0.05) cube(1);\n"
        "cone(r = 1, h = 2);\n"
        "difference() { ellipsoid(2); translate([0, 0, 1]) plane([0, 0, 1], 0); }\n";
    CsgMem mem = {0};
    char *text = dump_of(script, &mem);
    /* every extension kind shows up under its own name */
    const char *names[] = {"ellipsoid(", "paraboloid(", "hyperboloid(", "plane(", "quadric(",
                           "material("};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        cr_expect(strstr(text, names[i]) != NULL, "no %s in:\n%s", names[i], text);
    free(text);
    expect_round_trip(script);
}

Test(dump, openscad_cases_round_trip)
{
    for (size_t i = 0; i < sizeof cases / sizeof *cases; i++)
        expect_round_trip(cases[i].script);
}

/* ---- Known differences from OpenSCAD (disabled until fixed) -------------------------------- */

/* An `if` whose condition is false and that has no `else` leaves no node at all in
 * OpenSCAD; qcsg writes an empty group(). */
Test(dump_openscad_bugs, false_if_without_else, .disabled = true)
{
    expect_dump(
        "cube(1); if (false) cube(9); cube(2);\n",
        "cube(size = [1, 1, 1], center = false);\n"
        "cube(size = [2, 2, 2], center = false);\n"
        "\n");
}

/* OpenSCAD writes the parameters of primitives (cube, sphere, cylinder, resize) with C++
 * iostream's default format (%g: 1e-05, 1e+07, ties to even), while matrices and polyhedron
 * points use the echo format (lang_format_number).  qcsg uses the echo format everywhere. */
Test(dump_openscad_bugs, primitive_number_format, .disabled = true)
{
    expect_dump(
        "cube([1e-7, 1234567, 1e100]); sphere(1e-5); cylinder(h = 1e-5, "
        "r1 = 1e7, r2 = 2, $fn = 1e6); resize([1e-5, 1e7, "
        "1]) cube(1); cube([123456.5, 0.00001, 1e6]);\n",
        "cube(size = [1e-07, 1.23457e+06, 1e+100], center = false);\n"
        "sphere($fn = 0, $fa = 12, $fs = 2, r = 1e-05);\n"
        "cylinder($fn = 1e+06, $fa = 12, $fs = 2, h = 1e-05, r1 = 1e+07, r2 = 2, "
        "center = false);\n"
        "resize(newsize = [1e-05,1e+07,1], auto = [0,0,0], convexity = 0) {\n"
        "\tcube(size = [1, 1, 1], center = false);\n"
        "}\n"
        "cube(size = [123456, 1e-05, 1e+06], center = false);\n"
        "\n");
}

/* render(convexity = N) keeps N in OpenSCAD; qcsg always writes convexity = 1. */
Test(dump_openscad_bugs, render_convexity, .disabled = true)
{
    expect_dump(
        "render(convexity = 2) cube(1);\n",
        "render(convexity = 2) {\n"
        "\tcube(size = [1, 1, 1], center = false);\n"
        "}\n"
        "\n");
}

/* polyhedron's convexity is an integer in OpenSCAD (2.7 is written 2). */
Test(dump_openscad_bugs, polyhedron_convexity, .disabled = true)
{
    expect_dump(
        "polyhedron(points=[[0,0,0],[1,0,0],[0,1,0],[0,0,1]], "
        "faces=[[0,1,2],[0,3,1],[0,2,3],[1,3,2]], convexity = 2.7);\n",
        "polyhedron(points = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], "
        "faces = [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], convexity = 2);\n"
        "\n");
}

/* OpenSCAD keeps colours in single precision and writes them with %g: 0.1234565 becomes the
 * float 0.12345650047..., written 0.123457; 1e-5 is written 1e-05. */
Test(dump_openscad_bugs, color_precision, .disabled = true)
{
    expect_dump(
        "color([0.1234565, 1e-5, 0.5, 1]) cube(1);\n",
        "color([0.123457, 1e-05, 0.5, 1]) {\n"
        "\tcube(size = [1, 1, 1], center = false);\n"
        "}\n"
        "\n");
}

/* OpenSCAD clamps $fa below 0.01 (warning "$fa too small - clamping to 0.010000"). */
Test(dump_openscad_bugs, fa_clamp, .disabled = true)
{
    expect_dump(
        "sphere(1, $fa = 0.001);\n",
        "sphere($fn = 0, $fa = 0.01, $fs = 2, r = 1);\n"
        "\n");
}
