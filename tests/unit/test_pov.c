/* test_pov.c - the POV-Ray exporter in-process: scripts run through lang_run_string, the
 * camera resolved as `qcsg pov` resolves it, the SDL captured in memory and checked for the
 * mapping of docs/pov.md: the header, exact numbers, colours sRGB vs linear, scheme and cut
 * colours, plane d/|n|, quadrics inverted in intersections, lights (a parallel light's
 * direction exactly the renderer's), empty solids left out, #declare of repeated subtrees,
 * warnings, and the atomic file write.  Images against POV-Ray are tests/pov/run.sh. */
#include <criterion/criterion.h>

#include "csg.h"
#include "lang.h"
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct Out {
    char *sdl;          /* the export (malloc) */
    int rc;
    int warnings;
    char last_warning[512];
} Out;

static void on_msg(void *ctx, RenderLevel level, CsgPlace where, const char *text)
{
    Out *o = ctx;
    if (level == RENDER_WARNING)
        snprintf(o->last_warning, sizeof o->last_warning, "%u: %s", where.line, text);
}

/* Runs script, resolves the default view for w x h and exports; o->sdl holds the SDL. */
static void export_script(const char *script, int w, int h, bool mask, Out *o)
{
    CsgMem mem = {0};
    LangOptions lo = {0};
    CsgScene *s = NULL;
    cr_assert_eq(lang_run_string("t.scad", script, strlen(script), &lo, &mem, &s), LANG_OK);
    RenderDiag d = {on_msg, o, 0, 0};
    RenderView v;
    render_view_init(&v);
    RenderCamera cam;
    cr_assert_eq(render_camera_resolve(s, NULL, &v, w, h, &cam, &d), RENDER_OK);
    RenderPovOptions po;
    render_pov_options_init(&po);
    po.width = w;
    po.height = h;
    po.mask = mask;
    po.mem = &mem;
    size_t len = 0;
    FILE *f = open_memstream(&o->sdl, &len);
    o->rc = render_pov_write(s, &cam, &po, f, &d);
    fclose(f);
    o->warnings = d.warnings;
    csg_scene_free(s);
    cr_assert_eq(mem.used, 0, "memory all returned (%zu bytes left)", mem.used);
}

static int occurrences(const char *hay, const char *needle)
{
    int n = 0;
    for (const char *p = strstr(hay, needle); p; p = strstr(p + 1, needle))
        n++;
    return n;
}

#define HAS(o, text) cr_assert(strstr((o).sdl, text), "missing '%s' in:\n%s", text, (o).sdl)
#define LACKS(o, text) cr_assert(!strstr((o).sdl, text), "unexpected '%s' in:\n%s", text, (o).sdl)

Test(pov, header_is_pov37_with_gamma_and_trace_level)
{
    Out o = {0};
    export_script("light(position=[1,2,3]); sphere(1);", 64, 48, false, &o);
    cr_assert_eq(o.rc, RENDER_OK);
    HAS(o, "#version 3.7;\n");
    HAS(o, "global_settings { assumed_gamma 1.0 max_trace_level 5 }");
    HAS(o, "light_source { <1, 2, 3>, color rgb <1, 1, 1> }");
    HAS(o, "sphere { <0, 0, 0>, 1 pigment");
    free(o.sdl);
}

Test(pov, camera_vectors_round_trip_exactly)
{
    Out o = {0};
    export_script("camera(eye=[0.1, -7, 123456789.125], center=[0,0,0], fov=30); "
                  "light(position=[0,0,9]); sphere(1);", 90, 60, false, &o);
    HAS(o, "location <0.1, -7, 123456789.125>");
    /* every number of the camera block reads back as the renderer's double */
    RenderCamera cam;
    RenderDiag d = {0};
    double eye[3] = {0.1, -7, 123456789.125}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    cr_assert_eq(render_camera_look(eye, at, up, 30, false, 0, 90.0 / 60, &cam, &d), 0);
    const char *p = strstr(o.sdl, "right <");
    cr_assert(p);
    double r[3];
    cr_assert_eq(sscanf(p, "right <%lf, %lf, %lf>", &r[0], &r[1], &r[2]), 3);
    for (int i = 0; i < 3; i++)
        cr_assert(r[i] == cam.right[i], "right[%d] %.17g vs %.17g", i, r[i], cam.right[i]);
    free(o.sdl);
}

Test(pov, color_is_srgb_material_color_is_rgb)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); color([1, 0.5, 0]) cube(1); "
                  "material(color=[0.3, 0.7, 0.9], phong=0.5) sphere(1);", 32, 32, false, &o);
    HAS(o, "pigment { srgb <1, 0.5, 0> }");
    HAS(o, "pigment { rgb <0.3, 0.7, 0.9> } finish { phong 0.5 }");
    free(o.sdl);
}

Test(pov, scheme_face_and_cut_colours_by_parity)
{
    Out o = {0};
    /* A - (B - C): B's surface is a cut face, C's a face again */
    export_script("light(position=[9,9,9]); difference() { cube(4, center=true); "
                  "difference() { sphere(2.5); sphere(1); } }", 32, 32, false, &o);
    double face[3], cut[3], bg[3];
    render_scheme_colors(face, cut, bg);
    int nface = 0, ncut = 0;
    const char *key = "pigment { rgb <";
    for (const char *p = strstr(o.sdl, key); p; p = strstr(p + 1, key)) {
        double c[3];
        cr_assert_eq(sscanf(p, "pigment { rgb <%lf, %lf, %lf>", &c[0], &c[1], &c[2]), 3);
        bool f = true, k = true;
        for (int i = 0; i < 3; i++) {
            f &= (float)c[i] == (float)face[i];
            k &= (float)c[i] == (float)cut[i];
        }
        nface += f;
        ncut += k;
    }
    cr_assert_eq(nface, 2, "cube and inner sphere in the face colour:\n%s", o.sdl);
    cr_assert_eq(ncut, 1, "outer sphere in the cut colour:\n%s", o.sdl);
    free(o.sdl);
}

Test(pov, no_lights_writes_the_default_pair_and_scheme_finish)
{
    Out o = {0};
    export_script("cube(2);", 32, 32, false, &o);
    cr_assert_eq(occurrences(o.sdl, "parallel point_at <0, 0, 0> shadowless"), 2);
    HAS(o, "finish { ambient 0.03 diffuse 1.43 brilliance 1.725 }");
    HAS(o, "background { rgb <1, 1, 0.78");
    free(o.sdl);
}

Test(pov, parallel_light_direction_is_exactly_the_renderers)
{
    Out o = {0};
    export_script("light(direction=[0.3, -1, 0.6]); sphere(1);", 32, 32, false, &o);
    const char *p = strstr(o.sdl, "light_source { <");
    cr_assert(p);
    double pos[3];
    cr_assert_eq(sscanf(p, "light_source { <%lf, %lf, %lf>", &pos[0], &pos[1], &pos[2]), 3);
    /* POV-Ray: L = -normalize(point_at - location) with point_at 0 */
    double v[3] = {0.3, -1, 0.6}, lp = sqrt(pos[0] * pos[0] + pos[1] * pos[1] + pos[2] * pos[2]);
    double lv = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    cr_assert(lp > 1e7, "the light lies beyond POV-Ray's reach (%g)", lp);
    for (int i = 0; i < 3; i++)
        cr_assert(-(-pos[i] / lp) == v[i] / lv, "axis %d", i);
    free(o.sdl);
}

Test(pov, plane_offset_divided_by_the_normal_length)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); plane(n=[0, 0, 2], d=-1);", 32, 32, false, &o);
    HAS(o, "plane { <0, 0, 2>, -0.5");
    free(o.sdl);
}

Test(pov, quadric_in_an_intersection_is_written_inverted)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); intersection() { sphere(2); "
                  "quadric(coef=[-1,0,-1,0,0,0,0,0,0,1]); } "
                  "translate([5,0,0]) quadric(coef=[1,1,1,0,0,0,0,0,0,-1]);", 32, 32, false, &o);
    HAS(o, "quadric { <1, -0, 1>, <-0, -0, -0>, <-0, -0, -0>, -1 inverse");
    HAS(o, "quadric { <1, 1, 1>, <0, 0, 0>, <0, 0, 0>, -1 pigment");
    LACKS(o, "union");
    free(o.sdl);
}

Test(pov, bounded_paraboloid_is_an_intersection_with_its_cap)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); translate([1,0,0]) paraboloid(r=1, h=2);", 32, 32,
                  false, &o);
    HAS(o, "intersection {");
    HAS(o, "quadric { <-1, -1, -0>, <-0, -0, -0>, <-0, -0, 0.5>, -0 inverse");
    HAS(o, "plane { <0, 0, 1>, 2");
    HAS(o, "translate <1, 0, 0>\n}");
    free(o.sdl);
}

Test(pov, one_matrix_per_object)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); translate([1,2,3]) rotate([0,0,90]) "
                  "scale([2,1,1]) cube(1);", 32, 32, false, &o);
    cr_assert_eq(occurrences(o.sdl, "matrix <"), 1, "%s", o.sdl);
    HAS(o, "matrix <0, 2, 0,  -1, 0, 0,  0, 0, 1,  1, 2, 3>");
    LACKS(o, "rotate");
    free(o.sdl);
}

Test(pov, empty_solids_and_background_subtrees_are_left_out)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); cube(0); %sphere(1); scale([1,0,1]) cube(1); "
                  "difference() { cylinder(h=2, r=1); sphere(0); }", 32, 32, false, &o);
    LACKS(o, "box");
    LACKS(o, "sphere");
    LACKS(o, "difference");
    HAS(o, "cylinder { <0, 0, 0>, <0, 0, 2>, 1");
    free(o.sdl);
}

Test(pov, repeated_subtree_is_declared_once)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); module m() { union() { cube(1); sphere(0.7); } } "
                  "for (i = [0:3]) translate([2*i, 0, 0]) m();", 32, 32, false, &o);
    cr_assert_eq(occurrences(o.sdl, "#declare Qcsg_1 ="), 1, "%s", o.sdl);
    cr_assert_eq(occurrences(o.sdl, "#declare"), 1);
    cr_assert_eq(occurrences(o.sdl, "object { Qcsg_1"), 4);
    cr_assert_eq(occurrences(o.sdl, "box {"), 1);
    free(o.sdl);
}

Test(pov, different_materials_are_not_shared)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); color([1,0,0]) cube(1); "
                  "translate([2,0,0]) color([0,1,0]) cube(1);", 32, 32, false, &o);
    LACKS(o, "#declare");
    cr_assert_eq(occurrences(o.sdl, "box {"), 2);
    free(o.sdl);
}

/* The lights stay, lighting nothing (ambient 1, diffuse 0): POV-Ray counts them when it
 * decides to build the bounding tree, which decides rays through box edges. */
Test(pov, mask_is_flat_white_on_black_keeping_the_lights)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); color([1,0,0]) cube(1);", 32, 32, true, &o);
    HAS(o, "light_source { <0, 0, 9>");
    LACKS(o, "pigment { srgb");
    HAS(o, "background { rgb <0, 0, 0> }");
    HAS(o, "#default { texture { pigment { rgb <1, 1, 1> } finish { ambient 1 diffuse 0 } } }");
    free(o.sdl);
}

Test(pov, polygon_faces_are_split_into_triangles)
{
    Out o = {0};
    export_script("light(position=[0,0,9]); polyhedron(points=[[0,0,0],[1,0,0],[1,1,0],[0,1,0],"
                  "[0,0,1]], faces=[[0,1,2,3],[0,4,1],[1,4,2],[2,4,3],[3,4,0]]);", 32, 32,
                  false, &o);
    HAS(o, "mesh2 {");
    HAS(o, "face_indices { 6,");
    HAS(o, "inside_vector <0, 0, 1>");
    cr_assert_eq(o.warnings, 0, "%s", o.last_warning);
    free(o.sdl);
}

/* The area of the triangles of the export's first mesh, in the z = 0 plane. */
static double mesh_area(const char *sdl, const double (*pts)[2])
{
    const char *p = strstr(sdl, "face_indices {");
    cr_assert(p);
    int n;
    cr_assert_eq(sscanf(p, "face_indices { %d", &n), 1);
    double total = 0;
    for (int t = 0; t < n; t++) {
        p = strchr(p + 1, '<');
        unsigned a, b, c;
        cr_assert_eq(sscanf(p, "<%u, %u, %u>", &a, &b, &c), 3);
        double ar = (pts[b][0] - pts[a][0]) * (pts[c][1] - pts[a][1]) -
                    (pts[b][1] - pts[a][1]) * (pts[c][0] - pts[a][0]);
        total += fabs(ar) / 2;
    }
    return total;
}

Test(pov, non_convex_faces_are_ear_clipped_not_fanned)
{
    /* an L of area 3 whose first point sees the notch: a fan from it would overlap */
    static const double pts[6][2] = {{2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 0}, {2, 0}};
    Out o = {0};
    export_script("light(position=[0,0,9]); polyhedron(points=[[2,1,0],[1,1,0],[1,2,0],[0,2,0],"
                  "[0,0,0],[2,0,0]], faces=[[0,1,2,3,4,5]]);", 32, 32, false, &o);
    HAS(o, "face_indices { 4,");
    cr_assert_float_eq(mesh_area(o.sdl, pts), 3.0, 1e-12, "%s", o.sdl);
    cr_assert_eq(o.warnings, 0, "%s", o.last_warning);
    free(o.sdl);
}

/* o has exactly one warning, placed at line (its "N: " prefix) and naming word; frees o's SDL. */
static void one_warning_at(Out *o, const char *line, const char *word)
{
    cr_assert_eq(o->warnings, 1);
    cr_assert(strncmp(o->last_warning, line, strlen(line)) == 0 && strstr(o->last_warning, word),
              "%s", o->last_warning);
    free(o->sdl);
}

Test(pov, alpha_warns_once)
{
    Out o = {0};
    export_script("light(position=[0,0,9]);\ncolor([1,0,0,0.5])\n  cube(1);\n"
                  "color([0,1,0,0.2]) sphere(1);", 32, 32, false, &o);
    /* placed at the colour that has it, the first color() (line 2), not at its cube (line 3) */
    one_warning_at(&o, "2: ", "alpha");
}

Test(pov, light_warnings_are_placed_at_the_light)
{
    Out o = {0};
    export_script("sphere(1);\nlight(position=[0,0,9]);\n\n  light(direction=[1,1,1], "
                  "fade_power=2);", 32, 32, false, &o);
    one_warning_at(&o, "4: ", "fade");
}

Test(pov, export_to_a_file_is_atomic)
{
    CsgMem mem = {0};
    LangOptions lo = {0};
    CsgScene *s = NULL;
    const char *script = "light(position=[0,0,9]); sphere(1);";
    cr_assert_eq(lang_run_string("t.scad", script, strlen(script), &lo, &mem, &s), LANG_OK);
    RenderCamera cam;
    RenderView v;
    render_view_init(&v);
    RenderDiag d = {0};
    cr_assert_eq(render_camera_resolve(s, NULL, &v, 16, 16, &cam, &d), RENDER_OK);
    RenderPovOptions po;
    render_pov_options_init(&po);
    char dir[] = "/tmp/qcsg-pov-XXXXXX";
    cr_assert(mkdtemp(dir));
    char path[256];
    snprintf(path, sizeof path, "%s/a.pov", dir);
    cr_assert_eq(render_pov_export(s, &cam, &po, path, &d), RENDER_OK);
    cr_assert_eq(access(path, R_OK), 0);
    char bad[300];
    snprintf(bad, sizeof bad, "%s/no/such/b.pov", dir);
    cr_assert_eq(render_pov_export(s, &cam, &po, bad, &d), RENDER_EX_IO);
    cr_assert_eq(d.errors, 1);
    remove(path);
    cr_assert_eq(rmdir(dir), 0, "nothing else left in the folder");
    csg_scene_free(s);
}

/* Smooth shading reaches POV-Ray as the kernel computes it: one normal per triangle corner
 * (here a cube smoothed across its 90-degree edges), indexed by normal_indices; a flat mesh
 * has neither. */
Test(pov, crease_normals_are_exported_per_corner)
{
    const char *cube = "polyhedron(points=[[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0,0,1],[1,0,1],"
                       "[1,1,1],[0,1,1]], faces=[[0,1,2,3],[4,5,1,0],[7,6,5,4],[5,6,2,1],"
                       "[6,7,3,2],[7,4,0,3]]";
    char script[512];
    snprintf(script, sizeof script, "light(position=[0,0,9]); %s, crease_angle=100);", cube);
    Out o = {0};
    export_script(script, 32, 32, false, &o);
    HAS(o, "face_indices { 12,");
    HAS(o, "normal_vectors { 36,");
    HAS(o, "normal_indices { 12,");
    cr_assert_eq(o.warnings, 0, "%s", o.last_warning);
    free(o.sdl);
    snprintf(script, sizeof script, "light(position=[0,0,9]); %s);", cube);
    Out flat = {0};
    export_script(script, 32, 32, false, &flat);
    HAS(flat, "face_indices { 12,");
    cr_assert_null(strstr(flat.sdl, "normal_vectors"), "%s", flat.sdl);
    free(flat.sdl);
}
