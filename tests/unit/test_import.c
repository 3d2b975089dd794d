/* test_import.c - import() of STL (ASCII and binary) and OFF through the language into the
 * kernel: the tree dump against OpenSCAD's, merged points and face winding, exact volumes,
 * and malformed files rejected with their place.  Each test runs in a fresh temporary folder
 * holding the fixtures, their modification time set so the dump's timestamp is fixed. */
#include "lang.h"

#include <criterion/criterion.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/time.h>
#include <unistd.h>

static char dir[64];

/* A tetrahedron with corners 0, x, y, z; counter-clockwise seen from outside. */
static const char tetra_stl[] =
    "solid t\n"
    "facet normal 0 0 -1\n outer loop\n  vertex 0 0 0\n  vertex 0 1 0\n  vertex 1 0 0\n"
    " endloop\nendfacet\n"
    "facet normal 0 -1 0\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 0 1\n"
    " endloop\nendfacet\n"
    "facet normal -1 0 0\n outer loop\n  vertex 0 0 0\n  vertex 0 0 1\n  vertex 0 1 0\n"
    " endloop\nendfacet\n"
    "FACET NORMAL 1 1 1\n OUTER LOOP\n  VERTEX 1 0 0\n  VERTEX 0 1 0\n  VERTEX 0 0 1\n"
    " ENDLOOP\nENDFACET\n"
    "endsolid t\n";

static const char tetra_off[] =
    "OFF\n# a comment\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3 255 0 0\n";

static void put(const char *name, const void *data, size_t len)
{
    FILE *f = fopen(name, "wb");
    cr_assert_not_null(f);
    cr_assert_eq(fwrite(data, 1, len, f), len);
    cr_assert_eq(fclose(f), 0);
    struct timeval tv[2] = {{1700000000, 0}, {1700000000, 0}};
    cr_assert_eq(utimes(name, tv), 0);
}

static void le32(unsigned char *b, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        b[i] = (unsigned char)(v >> (8 * i));
}

/* The tetrahedron as binary STL, its header starting with "solid" as many exporters write. */
static size_t tetra_binary(unsigned char *b)
{
    static const float tris[4][9] = {{0, 0, 0, 0, 1, 0, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 0, 0, 1},
                                     {0, 0, 0, 0, 0, 1, 0, 1, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}};
    memset(b, 0, 84 + 4 * 50);
    memcpy(b, "solid binary", 12);
    le32(b + 80, 4);
    for (int t = 0; t < 4; t++)
        for (int k = 0; k < 9; k++) {
            uint32_t u;
            memcpy(&u, &tris[t][k], sizeof u);
            le32(b + 84 + 50 * t + 12 + 4 * k, u);
        }
    return 84 + 4 * 50;
}

static void setup(void)
{
    snprintf(dir, sizeof dir, "/tmp/qcsg-import-XXXXXX");
    cr_assert_not_null(mkdtemp(dir));
    cr_assert_eq(chdir(dir), 0);
    put("t.stl", tetra_stl, sizeof tetra_stl - 1);
    put("t.off", tetra_off, sizeof tetra_off - 1);
    unsigned char b[300];
    put("b.stl", b, tetra_binary(b));
}

static void teardown(void)
{
    static const char *const names[] = {"t.stl", "t.off", "b.stl", "bad.stl", "bad.off"};
    for (size_t i = 0; i < sizeof names / sizeof *names; i++)
        unlink(names[i]);
    cr_assert_eq(chdir("/"), 0);
    rmdir(dir);
}

TestSuite(import, .init = setup, .fini = teardown);

typedef struct Msgs { char text[2048]; size_t len; } Msgs;

static void on_message(void *ctx, const LangMessage *m)
{
    Msgs *s = ctx;
    s->len += (size_t)snprintf(s->text + s->len, sizeof s->text - s->len, "%d:%d: %s\n",
                               m->line, m->col, m->text);
}

static int run(const char *script, CsgMem *mem, CsgScene **out, Msgs *msgs)
{
    LangOptions o = {0};
    o.on_message = on_message;
    o.ctx = msgs;
    return lang_run_string("x.scad", script, strlen(script), &o, mem, out);
}

/* The expected text is what `openscad -o x.csg x.scad` wrote for this script beside t.stl
 * and t.off with modification time 1700000000 (OpenSCAD 2021.01). */
Test(import, dump_matches_openscad)
{
    CsgMem mem = {0};
    CsgScene *s = NULL;
    Msgs m = {0};
    cr_assert_eq(run("import(\"t.stl\");\n"
                     "import(file = \"t.off\", convexity = 4, layer = \"top\", origin = [1, -2], "
                     "scale = 2.5);\n"
                     "scale(2) import(\"t.stl\", $fn = 8);\n", &mem, &s, &m), LANG_OK, "%s",
                 m.text);
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    cr_assert_eq(lang_scene_dump(s, f), 0);
    fclose(f);
    cr_expect_str_eq(text,
        "import(file = \"t.stl\", layer = \"\", origin = [0, 0], scale = 1, convexity = 1, "
        "$fn = 0, $fa = 12, $fs = 2, timestamp = 1700000000);\n"
        "import(file = \"t.off\", layer = \"top\", origin = [1, -2], scale = 2.5, "
        "convexity = 4, $fn = 0, $fa = 12, $fs = 2, timestamp = 1700000000);\n"
        "multmatrix([[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [0, 0, 0, 1]]) {\n"
        "\timport(file = \"t.stl\", layer = \"\", origin = [0, 0], scale = 1, convexity = 1, "
        "$fn = 8, $fa = 12, $fs = 2, timestamp = 1700000000);\n"
        "}\n"
        "\n");
    free(text);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

/* An ASCII STL may end after its last facet, without endsolid. */
Test(import, ascii_stl_without_endsolid)
{
    const char *end = strstr(tetra_stl, "endsolid");
    put("bad.stl", tetra_stl, (size_t)(end - tetra_stl));
    CsgMem mem = {0};
    CsgScene *s = NULL;
    Msgs m = {0};
    cr_assert_eq(run("import(\"bad.stl\");", &mem, &s, &m), LANG_OK, "%s", m.text);
    cr_assert_eq(s->roots[0]->u.poly.nfaces, 4);
    csg_scene_free(s);
    cr_expect_eq(mem.used, 0);
}

/* Every format gives 4 merged points, 4 triangles wound as OpenSCAD's polyhedron (clockwise
 * from outside), a closed mesh, and the solid of volume 1/6 (exact: one closed mesh). */
Test(import, formats_give_the_same_closed_solid)
{
    const char *const files[] = {"t.stl", "b.stl", "t.off"};
    for (size_t i = 0; i < 3; i++) {
        CsgMem mem = {0};
        CsgScene *s = NULL;
        Msgs m = {0};
        char script[64];
        snprintf(script, sizeof script, "import(\"%s\");", files[i]);
        cr_assert_eq(run(script, &mem, &s, &m), LANG_OK, "%s: %s", files[i], m.text);
        cr_assert_eq(s->count, 1);
        const CsgNode *n = s->roots[0];
        cr_assert_eq(n->kind, CSG_POLYHEDRON);
        cr_assert_eq(n->u.poly.npoints, 4, "%s: corners merged", files[i]);
        cr_assert_eq(n->u.poly.nfaces, 4);
        uint32_t e[2];
        cr_assert_eq(csg_mesh_check(n, &mem, e), CSG_TOPO_CLOSED, "%s", files[i]);
        /* the first face, 0 -> y -> x read counter-clockwise, is stored x -> y -> 0 */
        const double *p = n->u.poly.points;
        const uint32_t *f = n->u.poly.indices;
        cr_assert(p[3 * f[0]] == 1 || p[3 * f[0] + 1] == 1, "%s", files[i]);
        const char *err = NULL;
        CsgWorld *w = csg_world_build(s, &mem, &err);
        cr_assert(w && !err);
        double verr, v = csg_world_volume(w, 1000, 1, &verr);
        cr_assert_float_eq(v, 1.0 / 6.0, 1e-15, "%s: volume %g", files[i], v);
        cr_assert_eq(verr, 0.0);
        double in[3] = {0.1, 0.1, 0.1}, out[3] = {0.5, 0.5, 0.5};
        cr_assert(csg_world_inside(w, in));
        cr_assert_not(csg_world_inside(w, out));
        csg_world_free(w);
        csg_scene_free(s);
        cr_expect_eq(mem.used, 0);
    }
}

static void expect_fail(const char *file, const void *data, size_t len, const char *want)
{
    put(file, data, len);
    CsgMem mem = {0};
    CsgScene *s = NULL;
    Msgs m = {0};
    char script[64];
    snprintf(script, sizeof script, "\n  import(\"%s\");", file);
    cr_assert_eq(run(script, &mem, &s, &m), LANG_EX_SCENE, "%s should fail", want);
    cr_assert_null(s);
    cr_assert(strstr(m.text, want), "want '%s' in:\n%s", want, m.text);
    cr_assert(strstr(m.text, "2:3: "), "located at the call:\n%s", m.text);
    cr_expect_eq(mem.used, 0);
}

Test(import, malformed_files_are_located_errors)
{
    const char v[] = "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n";
    expect_fail("bad.stl", v, sizeof v - 1, "line 4: expected three numbers after 'vertex'");
    const char k[] = "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 0\nendloop\n";
    expect_fail("bad.stl", k, sizeof k - 1, "line 5: expected 'vertex', found 'endloop'");
    const char u[] = "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n"
                     " vertex 0 1 0\n endloop\n";
    expect_fail("bad.stl", u, sizeof u - 1, "expected 'endfacet', found the end of the file");
    const char q[] = "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n"
                     " vertex 0 1 0\n vertex 1 1 0\n endloop\nendfacet\n";
    expect_fail("bad.stl", q, sizeof q - 1, "line 7: expected 'endloop', found 'vertex'");
    const char nan[] = "solid x\nfacet normal 0 0 1\n outer loop\n vertex nan 0 0\n";
    expect_fail("bad.stl", nan, sizeof nan - 1, "line 4: a coordinate is not a finite number");
    unsigned char b[300];
    size_t n = tetra_binary(b);
    b[0] = 'x';  /* not "solid": binary, but a byte short */
    expect_fail("bad.stl", b, n - 1, "a binary STL of 4 triangles has 284 bytes, this file 283");
    const char e[] = "solid empty\nendsolid empty\n";
    expect_fail("bad.stl", e, sizeof e - 1, "the file holds no face");
    const char o1[] = "4 1 0\n0 0 0\n";
    expect_fail("bad.off", o1, sizeof o1 - 1, "not an OFF file");
    const char o2[] = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
    expect_fail("bad.off", o2, sizeof o2 - 1, "line 6: face 0: expected a point index from 0 to 2");
    const char o3[] = "OFF\n3 1 0\n0 0 0\n1 0\n";
    expect_fail("bad.off", o3, sizeof o3 - 1, "line 5: expected point 1's three coordinates");
}

Test(import, missing_and_unknown_files_are_located_errors)
{
    CsgMem mem = {0};
    CsgScene *s = NULL;
    Msgs m = {0};
    cr_assert_eq(run("\n  import(\"none.stl\");", &mem, &s, &m), LANG_EX_SCENE);
    cr_assert(strstr(m.text, "2:3: import(\"none.stl\"): cannot read 'none.stl': No such file"),
              "%s", m.text);
    Msgs m2 = {0};
    cr_assert_eq(run("import(\"x.dxf\");", &mem, &s, &m2), LANG_EX_SCENE);
    cr_assert(strstr(m2.text, "1:1: import(\"x.dxf\"): qcsg imports .stl and .off files only"),
              "%s", m2.text);
    Msgs m3 = {0};
    cr_assert_eq(run("import(3);", &mem, &s, &m3), LANG_EX_SCENE);
    cr_assert(strstr(m3.text, "import() needs the name of an .stl or .off file"), "%s",
              m3.text);
    cr_expect_eq(mem.used, 0);
}

/* qcsg's mesh arguments survive the dump: read back, a dump gives itself again. */
Test(import, extensions_round_trip)
{
    const char *script =
        "polyhedron([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], "
        "[[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], crease_angle = 25,\n"
        "           normals = [[-1, -1, -1], [1, 0, 0], [0, 1, 0], [0, 0, 1]]);\n"
        "polygon3d([[0, 0, 0], [4, 0, 0], [4, 4, 0], [1, 1, 0], [3, 1, 0], [2, 3, 0]],\n"
        "          [[0, 1, 2], [3, 4, 5]], rule = \"nonzero\");\n"
        "import(\"t.off\", crease_angle = 30.5);\n";
    CsgMem mem = {0};
    char *once[2] = {NULL, NULL};
    const char *text = script;
    for (int k = 0; k < 2; k++) {
        CsgScene *s = NULL;
        Msgs m = {0};
        cr_assert_eq(run(text, &mem, &s, &m), LANG_OK, "%s\n%s", text, m.text);
        size_t len = 0;
        FILE *f = open_memstream(&once[k], &len);
        cr_assert_eq(lang_scene_dump(s, f), 0);
        fclose(f);
        csg_scene_free(s);
        text = once[0];
    }
    cr_expect_str_eq(once[1], once[0]);
    cr_expect(strstr(once[0], "timestamp = 1700000000, crease_angle = 30.5);"), "%s", once[0]);
    cr_expect(strstr(once[0], "rule = \"nonzero\""), "%s", once[0]);
    free(once[0]);
    free(once[1]);
    cr_expect_eq(mem.used, 0);
}
