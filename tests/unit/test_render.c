/* test_render.c - the renderer on scenes built directly in the scene model: the worked
 * example of reference §14 to the byte, analytic pixel values of the shading terms, the
 * camera rules of §2, the encode of §4.2, thread-count invariance, deterministic
 * anti-aliasing, and the error paths of options and output. */
#include <criterion/criterion.h>

#include "csg.h"
#include "render.h"
#include "scene_fixture.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

TestSuite(render, .init = scene_setup, .fini = scene_teardown);

/* ---- scene building ---------------------------------------------------------------------- */

static CsgNode *node(CsgKind k, size_t nkids, CsgNode **kids)
{
    CsgNode *n = csg_node_new(scene, k);
    if (nkids) {
        n->children = csg_arena_alloc(&scene->arena, nkids * sizeof *kids);
        memcpy(n->children, kids, nkids * sizeof *kids);
        n->count = nkids;
    }
    return n;
}

static CsgNode *sphere(double r)
{
    CsgNode *n = node(CSG_SPHERE, 0, NULL);
    n->u.sphere.r = r;
    return n;
}

static CsgNode *translate(double x, double y, double z, CsgNode *kid)
{
    CsgNode *n = node(CSG_TRANSFORM, 1, &kid);
    CsgMat4 *m = csg_arena_alloc(&scene->arena, sizeof *m);
    csg_mat4_identity(m);
    m->m[0][3] = x;
    m->m[1][3] = y;
    m->m[2][3] = z;
    n->u.matrix = m;
    return n;
}

static CsgNode *paint(double r, double g, double b, CsgNode *kid)
{
    CsgNode *n = node(CSG_MATERIAL, 1, &kid);
    CsgMaterial *m = csg_arena_alloc(&scene->arena, sizeof *m);
    m->set = CSG_MAT_COLOR;
    m->color[0] = r;
    m->color[1] = g;
    m->color[2] = b;
    m->color[3] = 1;
    n->u.material = m;
    return n;
}

static CsgMaterial *material_of(CsgNode *n)
{
    return (CsgMaterial *)n->u.material;
}

static void add_root(CsgNode *n)
{
    CsgNode **r = csg_arena_alloc(&scene->arena, (scene->count + 1) * sizeof *r);
    if (scene->count)
        memcpy(r, scene->roots, scene->count * sizeof *r);
    r[scene->count++] = n;
    scene->roots = r;
}

static void add_light(double x, double y, double z, double c)
{
    CsgLight *l = csg_arena_alloc(&scene->arena, (scene->nlights + 1) * sizeof *l);
    if (scene->nlights)
        memcpy(l, scene->lights, scene->nlights * sizeof *l);
    CsgLight *n = &l[scene->nlights++];
    memset(n, 0, sizeof *n);
    n->kind = CSG_LIGHT_POINT;
    n->position[0] = x;
    n->position[1] = y;
    n->position[2] = z;
    n->color[0] = n->color[1] = n->color[2] = c;
    scene->lights = l;
}

/* The POV-Ray camera { location <0,0,-5> look_at <0,0,0> } of §14. */
static RenderCamera pov_camera_s14(void)
{
    RenderPovCamera pc;
    memset(&pc, 0, sizeof pc);
    pc.has_location = pc.has_look_at = true;
    pc.location[2] = -5;
    RenderCamera c;
    cr_assert_eq(render_camera_pov(&pc, &c, NULL), RENDER_OK);
    return c;
}

typedef struct Rendered {
    CsgWorld *w;
    RenderImage img;
    RenderStats st;
    int rc;
} Rendered;

static Rendered render_with(const RenderCamera *c, const RenderOptions *o)
{
    Rendered r;
    memset(&r, 0, sizeof r);
    const char *err = NULL;
    r.w = csg_world_build(scene, &mem, &err);
    cr_assert_not_null(r.w);
    RenderDiag d = {0};
    r.rc = render_image(scene, r.w, c, o, &r.img, &r.st, &d);
    return r;
}

static void rendered_fini(Rendered *r)
{
    render_image_fini(&r->img);
    csg_world_free(r->w);
}

static void pixel8(const RenderImage *img, int i, int j, uint8_t out[3])
{
    const float *p = img->rgb + 3 * ((size_t)j * (size_t)img->width + (size_t)i);
    for (int k = 0; k < 3; k++)
        out[k] = render_encode_srgb((double)p[k]);
}

static RenderOptions small(int w, int h)
{
    RenderOptions o;
    render_options_init(&o);
    o.width = w;
    o.height = h;
    o.mem = &mem;
    return o;
}

static void s14_scene(void)
{
    add_root(paint(0.8, 0.4, 0.2, sphere(1)));
    add_light(10, 10, -10, 1);
}

/* ---- the worked example -------------------------------------------------------------------- */

Test(render, worked_example_s14)
{
    s14_scene();
    RenderCamera c = pov_camera_s14();
    cr_assert_float_eq(c.right[0], 1.33, 1e-15);
    cr_assert_float_eq(c.up[1], 1.0, 1e-15);
    cr_assert_float_eq(c.direction[2], 1.0, 1e-15);
    RenderOptions o = small(64, 48);
    Rendered r = render_with(&c, &o);
    cr_assert_eq(r.rc, RENDER_OK);
    const float *lin = r.img.rgb + 3 * (24 * 64 + 32);
    cr_assert_float_eq((double)lin[0], 0.33717, 1e-5);
    cr_assert_float_eq((double)lin[1], 0.16858, 1e-5);
    cr_assert_float_eq((double)lin[2], 0.08429, 1e-5);
    uint8_t px[3];
    pixel8(&r.img, 32, 24, px);
    cr_assert(px[0] == 157 && px[1] == 114 && px[2] == 82, "got (%d,%d,%d)", px[0], px[1],
              px[2]);
    uint8_t corner[3];
    pixel8(&r.img, 0, 0, corner);  /* no background given: the scheme's #ffffe5 */
    cr_assert(corner[0] == 255 && corner[1] == 255 && corner[2] == 229);
    rendered_fini(&r);
}

Test(render, camera_ray_s14)
{
    RenderCamera c = pov_camera_s14();
    CsgRay ray;
    render_camera_ray(&c, 32.5 / 64 - 0.5, 0.5 - 24.5 / 48, &ray);
    cr_assert_float_eq(ray.d[0], 0.010390, 1e-6);
    cr_assert_float_eq(ray.d[1], -0.010416, 1e-6);
    cr_assert_float_eq(ray.d[2], 0.999892, 1e-6);
}

/* ---- analytic shading ------------------------------------------------------------------- */

/* One sphere seen head-on by an orthographic camera, lit from the camera: the centre pixel
 * has N = L = -D, so diffuse = Kd, phong = Kp, specular = Ks exactly. */
static const float *centre_of(Rendered *r, int w, int h)
{
    return r->img.rgb + 3 * ((size_t)(h / 2) * (size_t)w + (size_t)(w / 2));
}

static RenderCamera ortho_front(void)
{
    double eye[3] = {0, -10, 0}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    RenderCamera c;
    cr_assert_eq(render_camera_look(eye, at, up, 0, true, 4.0, 1.0, &c, NULL), RENDER_OK);
    return c;
}

Test(render, diffuse_phong_specular_at_normal_incidence)
{
    CsgNode *n = paint(0.5, 0.25, 1.0, sphere(1));
    CsgMaterial *m = material_of(n);
    m->set |= CSG_MAT_PHONG | CSG_MAT_SPECULAR | CSG_MAT_AMBIENT;
    m->phong = 0.25;
    m->specular = 0.125;
    m->ambient = 0.0;
    add_root(n);
    add_light(0, -100, 0, 1);
    RenderCamera c = ortho_front();
    RenderOptions o = small(9, 9);
    Rendered r = render_with(&c, &o);
    const float *p = centre_of(&r, 9, 9);
    /* the light is 99 units from the point, not at infinity: N.L = 1 to 1e-12 */
    double want[3] = {0.6 * 0.5 + 0.375, 0.6 * 0.25 + 0.375, 0.6 + 0.375};
    for (int k = 0; k < 3; k++)
        cr_assert_float_eq((double)p[k], want[k], 1e-6, "channel %d: %g", k, (double)p[k]);
    rendered_fini(&r);
}

Test(render, metallic_tints_highlights)
{
    CsgNode *n = paint(0.5, 0.5, 0.5, sphere(1));
    CsgMaterial *m = material_of(n);
    m->set |= CSG_MAT_PHONG | CSG_MAT_METALLIC | CSG_MAT_AMBIENT | CSG_MAT_DIFFUSE;
    m->phong = 1.0;
    m->metallic = 1.0;
    m->ambient = 0.0;
    m->diffuse = 0.0;
    add_root(n);
    add_light(0, -100, 0, 1);
    RenderCamera c = ortho_front();
    RenderOptions o = small(9, 9);
    Rendered r = render_with(&c, &o);
    /* x = 0: F = 0.014567225/1.2544 - 0.011612903 = 1.5e-9 - so Hc = P almost exactly */
    double f = 0.014567225 / (1.12 * 1.12) - 0.011612903;
    double want = 1.0 + (1.0 - f) * (0.5 - 1.0);
    cr_assert_float_eq((double)centre_of(&r, 9, 9)[0], want, 1e-6);
    rendered_fini(&r);
}

Test(render, shadow_blocks_diffuse_not_ambient)
{
    add_root(paint(1, 1, 1, sphere(1)));
    add_root(paint(1, 1, 1, translate(0, -3, 0, sphere(0.5))));  /* between light and sphere */
    add_light(0, -100, 0, 1);
    /* from the side, at the big sphere's lit face where the small one shadows it */
    double eye[3] = {-10, -1, 0}, at[3] = {0, -0.9, 0}, up[3] = {0, 0, 1};
    RenderCamera c;
    cr_assert_eq(render_camera_look(eye, at, up, 20, false, 0, 1.0, &c, NULL), RENDER_OK);
    RenderOptions o = small(1, 1);
    Rendered r = render_with(&c, &o);
    /* the centre ray hits the big sphere where the small one shadows the light */
    cr_assert_float_eq((double)r.img.rgb[0], (double)0.1f, 1e-7);
    cr_assert_gt(r.st.shadow_blocked, 0);
    rendered_fini(&r);
}

Test(render, reflection_sees_background_and_depth_limit)
{
    CsgNode *n = paint(0, 0, 0, sphere(1));
    CsgMaterial *m = material_of(n);
    m->set |= CSG_MAT_REFLECTION | CSG_MAT_AMBIENT | CSG_MAT_DIFFUSE;
    m->reflection = 0.5;
    m->ambient = 0;
    m->diffuse = 0;
    add_root(n);
    add_light(0, -100, 0, 1);
    scene->has_background = true;
    scene->background[0] = scene->background[1] = scene->background[2] = 1.0;
    RenderCamera c = ortho_front();
    RenderOptions o = small(9, 9);
    Rendered r = render_with(&c, &o);
    cr_assert_float_eq((double)centre_of(&r, 9, 9)[1], 0.5, 1e-6);  /* half the white background */
    cr_assert_gt(r.st.reflected_rays, 0);
    rendered_fini(&r);
    o.max_trace_level = 1;  /* the primary ray only: reflections are cut off as black */
    r = render_with(&c, &o);
    cr_assert_float_eq((double)centre_of(&r, 9, 9)[1], 0.0, 1e-12);
    rendered_fini(&r);
}

Test(render, fade_halves_at_fade_distance)
{
    add_root(paint(1, 1, 1, sphere(1)));
    add_light(0, -11, 0, 1);
    scene->lights[0].fade_distance = 10;
    scene->lights[0].fade_power = 2;
    RenderCamera c = ortho_front();
    RenderOptions o = small(9, 9);
    Rendered r = render_with(&c, &o);
    /* distance 10 = fade_distance: attenuation 2/(1+1) = 1 */
    cr_assert_float_eq((double)centre_of(&r, 9, 9)[0], (double)0.1f + (double)0.6f, 1e-6);
    rendered_fini(&r);
}

Test(render, cut_faces_get_the_cut_colour)
{
    CsgNode *kids[2] = {sphere(1), translate(0, -1, 0, sphere(0.6))};
    add_root(node(CSG_DIFFERENCE, 2, kids));
    RenderCamera c = ortho_front();
    RenderOptions o = small(9, 9);
    Rendered r = render_with(&c, &o);
    double face[3], cut[3], bg[3];
    render_scheme_colors(face, cut, bg);
    const float *p = centre_of(&r, 9, 9);  /* inside the dent: the cutter's surface */
    cr_assert_float_eq((double)(p[1] / p[0]), cut[1] / cut[0], 1e-5);
    rendered_fini(&r);
}

/* ---- cameras -------------------------------------------------------------------------------- */

Test(render, pov_camera_defaults_and_angle)
{
    RenderPovCamera pc;
    memset(&pc, 0, sizeof pc);
    RenderCamera c;
    cr_assert_eq(render_camera_pov(&pc, &c, NULL), RENDER_OK);
    cr_assert_float_eq(c.right[0], 1.33, 0);
    pc.has_angle = true;
    pc.angle = 90;
    cr_assert_eq(render_camera_pov(&pc, &c, NULL), RENDER_OK);
    cr_assert_float_eq(c.direction[2], 0.5 * 1.33, 1e-15);
    pc.angle = 180;
    RenderDiag d = {0};
    cr_assert_eq(render_camera_pov(&pc, &c, &d), RENDER_EX_SCENE);
    cr_assert_eq(d.errors, 1);
}

/* §2.4: the look_at form with sky z, right -x*W/H and angle hfov equals the explicit form. */
Test(render, pov_look_at_form_matches_explicit_form)
{
    double eye[3] = {3, -7, 4}, at[3] = {0.5, 0, 1}, up[3] = {0, 0, 1}, aspect = 4.0 / 3.0;
    double vfov = 30;
    RenderCamera a;
    cr_assert_eq(render_camera_look(eye, at, up, vfov, false, 0, aspect, &a, NULL), RENDER_OK);
    RenderPovCamera pc;
    memset(&pc, 0, sizeof pc);
    pc.has_location = pc.has_sky = pc.has_right = pc.has_angle = pc.has_look_at = true;
    memcpy(pc.location, eye, sizeof eye);
    memcpy(pc.look_at, at, sizeof at);
    pc.sky[2] = 1;
    pc.right[0] = -aspect;
    pc.angle = 2 * atan(tan(vfov * M_PI / 360) * aspect) * 180 / M_PI;
    RenderCamera b;
    cr_assert_eq(render_camera_pov(&pc, &b, NULL), RENDER_OK);
    for (int i = 0; i < 3; i++) {
        double da = a.direction[i] / a.direction[0], db = b.direction[i] / b.direction[0];
        cr_assert_float_eq(da, db, 1e-12);
        cr_assert_float_eq(a.right[i], b.right[i], 1e-12);
        cr_assert_float_eq(a.up[i], b.up[i], 1e-12);
    }
}

Test(render, degenerate_cameras_are_errors)
{
    double eye[3] = {1, 2, 3}, up[3] = {0, 0, 1}, zero[3] = {0, 0, 0};
    RenderCamera c;
    RenderDiag d = {0};
    cr_assert_eq(render_camera_look(eye, eye, up, 30, false, 0, 1, &c, &d), RENDER_EX_SCENE);
    cr_assert_eq(render_camera_look(eye, zero, zero, 30, false, 0, 1, &c, &d),
                 RENDER_EX_SCENE);
    cr_assert_eq(render_camera_look(eye, zero, up, 0, false, 0, 1, &c, &d), RENDER_EX_SCENE);
    cr_assert_eq(render_camera_look(eye, zero, up, 30, true, -1, 1, &c, &d), RENDER_EX_SCENE);
    double nan3[3] = {(double)NAN, 0, 0};
    cr_assert_eq(render_camera_look(nan3, zero, up, 30, false, 0, 1, &c, &d), RENDER_EX_SCENE);
    cr_assert_eq(d.errors, 5);
    /* looking straight down or up with up = z: a note (no warning) and OpenSCAD's picture,
     * +Y up the screen; +X right from above, left from below */
    double top[3] = {0, 0, 10}, bottom[3] = {0, 0, -10};
    cr_assert_eq(render_camera_look(top, zero, up, 30, false, 0, 1, &c, &d), RENDER_OK);
    cr_assert_eq(d.warnings, 0);
    cr_assert(c.up[1] > 0 && c.right[0] > 0, "from above: up %g, right %g", c.up[1], c.right[0]);
    cr_assert_eq(render_camera_look(bottom, zero, up, 30, false, 0, 1, &c, &d), RENDER_OK);
    cr_assert(c.up[1] > 0 && c.right[0] < 0, "from below: up %g, right %g", c.up[1], c.right[0]);
}

/* OpenSCAD's default view of cube(10, center=true) (reference §18): eye from -Y/+X, 35 degrees
 * up, and the cube framed by viewall. */
Test(render, openscad_default_view)
{
    CsgNode *n = node(CSG_CUBE, 0, NULL);
    n->u.cube.size[0] = n->u.cube.size[1] = n->u.cube.size[2] = 10;
    n->u.cube.center = true;
    add_root(n);
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    RenderView v;
    render_view_init(&v);
    RenderCamera c;
    cr_assert_eq(render_camera_resolve(scene, w, &v, 512, 512, &c, NULL), RENDER_OK);
    double d = sqrt(300.0) / 2 / sin(22.5 * M_PI / 360);
    double rx = 55 * M_PI / 180, rz = 25 * M_PI / 180;
    cr_assert_float_eq(c.location[0], d * sin(rx) * sin(rz), 1e-9);
    cr_assert_float_eq(c.location[1], -d * sin(rx) * cos(rz), 1e-9);
    cr_assert_float_eq(c.location[2], d * cos(rx), 1e-9);
    cr_assert_float_eq(c.right[2], 0.0, 1e-12);
    cr_assert_float_eq(c.up[2], sin(rx), 1e-12);
    csg_world_free(w);
}

static CsgNode *cylinder(double h, double r, bool center)
{
    CsgNode *n = node(CSG_CYLINDER, 0, NULL);
    n->u.cylinder.h = h;
    n->u.cylinder.r1 = n->u.cylinder.r2 = r;
    n->u.cylinder.center = center;
    return n;
}

static CsgNode *cube_c(double s)
{
    CsgNode *n = node(CSG_CUBE, 0, NULL);
    n->u.cube.size[0] = n->u.cube.size[1] = n->u.cube.size[2] = s;
    n->u.cube.center = true;
    return n;
}

static double default_view_distance(void)
{
    RenderView v;
    render_view_init(&v);
    RenderCamera c;
    cr_assert_eq(render_camera_resolve(scene, NULL, &v, 100, 100, &c, NULL), RENDER_OK);
    return sqrt(c.location[0] * c.location[0] + c.location[1] * c.location[1] +
                c.location[2] * c.location[2]);
}

/* OpenSCAD frames an intersection by the union of its children's boxes, and a difference by
 * its first child only (its normal form's positive leaves). */
Test(render, openscad_framing_counts_positive_leaves)
{
    CsgNode *kids[2] = {cube_c(10), cylinder(40, 4, true)};
    add_root(node(CSG_INTERSECTION, 2, kids));
    double want = sqrt(100.0 + 100.0 + 1600.0) / 2 / sin(22.5 * M_PI / 360);
    cr_assert_float_eq(default_view_distance(), want, 1e-9);
    scene->roots[0]->kind = CSG_DIFFERENCE;
    cr_assert_float_eq(default_view_distance(), sqrt(300.0) / 2 / sin(22.5 * M_PI / 360),
                       1e-9);
}

Test(render, openscad_camera_options)
{
    add_root(cube_c(10));
    RenderView v;
    render_view_init(&v);
    v.kind = RENDER_VIEW_GIMBAL;  /* --camera=1,2,3,90,0,0,10: from -y, level */
    double g[7] = {1, 2, 3, 90, 0, 0, 10};
    memcpy(v.v, g, sizeof g);
    RenderCamera c;
    cr_assert_eq(render_camera_resolve(scene, NULL, &v, 200, 100, &c, NULL), RENDER_OK);
    cr_assert_float_eq(c.location[0], 1, 1e-12);
    cr_assert_float_eq(c.location[1], -8, 1e-12);
    cr_assert_float_eq(c.location[2], 3, 1e-12);
    cr_assert_float_eq(c.up[2], 1, 1e-12);
    cr_assert_float_eq(c.right[0], 2, 1e-12);  /* aspect 2 */
    v.projection = 1;  /* --projection=o: half-height d tan(fov/2) */
    cr_assert_eq(render_camera_resolve(scene, NULL, &v, 200, 100, &c, NULL), RENDER_OK);
    cr_assert(c.orthographic);
    cr_assert_float_eq(c.up[2], 2 * 10 * tan(22.5 * M_PI / 360), 1e-12);
    v.kind = RENDER_VIEW_VECTOR;  /* --camera=eye,centre with --viewall: the distance fits */
    double e[6] = {0, -5, 0, 0, 0, 0};
    memcpy(v.v, e, sizeof e);
    v.projection = -1;
    v.viewall = 1;
    cr_assert_eq(render_camera_resolve(scene, NULL, &v, 100, 100, &c, NULL), RENDER_OK);
    cr_assert_float_eq(c.location[1], -sqrt(300.0) / 2 / sin(22.5 * M_PI / 360), 1e-9);
}

/* ---- encode ----------------------------------------------------------------------------- */

Test(render, encode_is_povray_float_srgb)
{
    cr_assert_eq(render_encode_srgb(0.0), 0);
    cr_assert_eq(render_encode_srgb(-1.0), 0);
    cr_assert_eq(render_encode_srgb((double)NAN), 0);
    cr_assert_eq(render_encode_srgb(1.0), 255);
    cr_assert_eq(render_encode_srgb(7.0), 255);
    cr_assert_eq(render_encode_srgb(0.33717), 157);
    cr_assert_eq(render_encode_srgb(0.16858), 114);
    cr_assert_eq(render_encode_srgb(0.08429), 82);
    cr_assert_eq(render_encode_srgb(0.001), 3);  /* the linear segment: 12.92e-3 * 255 */
}

/* POV-Ray's encode, written out as the reference: float sRGB curve, clip, round. */
static uint8_t encode_reference(float x)
{
    float e = x <= 0.0031308f ? 12.92f * x : 1.055f * powf(x, 1.0f / 2.4f) - 0.055f;
    if (!(e > 0.0f))
        e = 0.0f;
    if (e > 1.0f)
        e = 1.0f;
    return (uint8_t)floorf(e * 255.0f + 0.5f);
}

/* The encoder's table stands on the curve never decreasing: every float of the power
 * segment (about 70 million, from just below 0.0031308 to above 1) and every 101st float
 * elsewhere must encode as the formula does. */
Test(render, encode_table_matches_formula_everywhere)
{
    uint32_t lo = 0x3b4d0000u, hi = 0x3f810000u;  /* 0.003128 .. 1.0078 */
    for (uint32_t b = 0; b < 0x7f800000u; b += b >= lo && b < hi ? 1 : 101) {
        float x;
        memcpy(&x, &b, sizeof x);
        uint8_t want = encode_reference(x);
        if (render_encode_srgb((double)x) != want)
            cr_assert_fail("float %a (bits %08x): table %d, formula %d", (double)x, b,
                           render_encode_srgb((double)x), want);
    }
    cr_assert_eq(render_encode_srgb((double)INFINITY), 255);
    cr_assert_eq(render_encode_srgb(-0.0), 0);
    cr_assert_eq(render_encode_srgb(1e-300), 0);  /* rounds to the float 0 */
}

/* ---- threads and anti-aliasing ----------------------------------------------------------- */

static void busy_scene(void)
{
    CsgNode *kids[2] = {sphere(1), translate(0.6, -0.6, 0.4, sphere(0.7))};
    add_root(node(CSG_DIFFERENCE, 2, kids));
    add_root(paint(0.2, 0.5, 0.9, translate(-1.2, 0.5, -0.3, sphere(0.5))));
    add_light(-5, -8, 6, 1);
}

static bool same_image(const RenderImage *a, const RenderImage *b)
{
    size_t n = 3 * (size_t)a->width * (size_t)a->height;
    return a->width == b->width && a->height == b->height &&
           memcmp(a->rgb, b->rgb, n * sizeof *a->rgb) == 0;
}

static void invariance(RenderAA aa)
{
    busy_scene();
    double eye[3] = {2, -6, 3}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    RenderCamera c;
    cr_assert_eq(render_camera_look(eye, at, up, 35, false, 0, 80.0 / 61, &c, NULL), 0);
    RenderOptions o = small(80, 61);
    o.aa = aa;
    o.threads = 1;
    Rendered a = render_with(&c, &o);
    int counts[] = {2, 3, 7};
    for (size_t k = 0; k < 3; k++) {
        o.threads = counts[k];
        Rendered b = render_with(&c, &o);
        cr_assert(same_image(&a.img, &b.img), "%d threads differ from 1", counts[k]);
        rendered_fini(&b);
    }
    Rendered again = render_with(&c, &o);
    cr_assert(same_image(&a.img, &again.img), "a second render differs");
    rendered_fini(&again);
    rendered_fini(&a);
}

Test(render, thread_count_invariance)
{
    invariance(RENDER_AA_OFF);
}

Test(render, grid_aa_is_deterministic)
{
    invariance(RENDER_AA_GRID);
}

Test(render, adaptive_aa_is_deterministic)
{
    invariance(RENDER_AA_ADAPTIVE);
}

Test(render, adaptive_aa_touches_only_edges)
{
    busy_scene();
    double eye[3] = {2, -6, 3}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    RenderCamera c;
    cr_assert_eq(render_camera_look(eye, at, up, 35, false, 0, 1, &c, NULL), 0);
    RenderOptions o = small(40, 40);
    Rendered a = render_with(&c, &o);
    o.aa = RENDER_AA_ADAPTIVE;
    Rendered b = render_with(&c, &o);
    cr_assert_gt(b.st.camera_rays, a.st.camera_rays);
    cr_assert_lt(b.st.camera_rays, a.st.camera_rays * 4);  /* far fewer than a full 3x3 */
    const float *pa = a.img.rgb, *pb = b.img.rgb;  /* the top-left corner is background */
    cr_assert(pa[0] == pb[0] && pa[1] == pb[1] && pa[2] == pb[2]);
    rendered_fini(&b);
    rendered_fini(&a);
}

/* ---- errors -------------------------------------------------------------------------------- */

Test(render, bad_sizes_are_usage_errors)
{
    s14_scene();
    RenderCamera c = pov_camera_s14();
    int sizes[][2] = {{0, 10}, {10, -1}, {40000, 10}, {30000, 30000}};
    for (size_t k = 0; k < 4; k++) {
        RenderOptions o = small(sizes[k][0], sizes[k][1]);
        Rendered r = render_with(&c, &o);
        cr_assert_eq(r.rc, RENDER_EX_USAGE, "size %dx%d", sizes[k][0], sizes[k][1]);
        cr_assert_null(r.img.rgb);
        rendered_fini(&r);
    }
}

Test(render, empty_scene_is_background_with_a_warning)
{
    add_light(0, 0, 10, 1);
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    RenderView v;
    render_view_init(&v);
    RenderCamera c;
    cr_assert_eq(render_camera_resolve(scene, w, &v, 8, 8, &c, NULL), RENDER_OK);
    RenderOptions o = small(8, 8);
    RenderImage img;
    RenderDiag d = {0};
    cr_assert_eq(render_image(scene, w, &c, &o, &img, NULL, &d), RENDER_OK);
    cr_assert_eq(d.warnings, 1);
    render_image_fini(&img);
    csg_world_free(w);
}

Test(render, camera_and_light_inside_solids_warn)
{
    add_root(sphere(10));
    add_light(1, 1, 1, 1);
    double eye[3] = {0, -1, 0}, at[3] = {0, 0, 0}, up[3] = {0, 0, 1};
    RenderCamera c;
    cr_assert_eq(render_camera_look(eye, at, up, 40, false, 0, 1, &c, NULL), 0);
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    RenderOptions o = small(4, 4);
    RenderImage img;
    RenderDiag d = {0};
    cr_assert_eq(render_image(scene, w, &c, &o, &img, NULL, &d), RENDER_OK);
    cr_assert_eq(d.warnings, 2);
    render_image_fini(&img);
    csg_world_free(w);
}

Test(render, writes_are_atomic_and_errors_reported)
{
    s14_scene();
    RenderCamera c = pov_camera_s14();
    RenderOptions o = small(16, 12);
    o.depth = o.normals = o.ids = true;
    Rendered r = render_with(&c, &o);
    char dir[] = "/tmp/qcsg-render-XXXXXX";
    cr_assert_not_null(mkdtemp(dir));
    char path[256];
    RenderDiag d = {0};
    const char *names[] = {"a.png", "a.ppm", "d.png", "n.png", "i.ppm"};
    RenderLayer layers[] = {RENDER_LAYER_COLOR, RENDER_LAYER_COLOR, RENDER_LAYER_DEPTH,
                            RENDER_LAYER_NORMAL, RENDER_LAYER_ID};
    for (int k = 0; k < 5; k++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[k]);
        cr_assert_eq(render_image_write(&r.img, layers[k], path, &d), RENDER_OK, "%s", path);
        cr_assert_eq(access(path, R_OK), 0);
        remove(path);
    }
    snprintf(path, sizeof path, "%s/no/such/dir/x.png", dir);
    cr_assert_eq(render_image_write(&r.img, RENDER_LAYER_COLOR, path, &d), RENDER_EX_IO);
    cr_assert_eq(render_output_check(path, &d), RENDER_EX_IO);
    snprintf(path, sizeof path, "%s/x.jpg", dir);
    cr_assert_eq(render_output_check(path, &d), RENDER_EX_USAGE);
    cr_assert_eq(rmdir(dir), 0, "no temporary file left behind");
    rendered_fini(&r);
}

Test(render, out_of_memory_is_reported_and_leaks_nothing)
{
    s14_scene();
    RenderCamera c = pov_camera_s14();
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    size_t before = mem.used;
    mem.limit = mem.used + 4096;  /* room for the lights, not for an 800x600 image */
    RenderOptions o = small(800, 600);
    RenderImage img;
    RenderDiag d = {0};
    cr_assert_eq(render_image(scene, w, &c, &o, &img, NULL, &d), RENDER_EX_INTERNAL);
    cr_assert_eq(d.errors, 1);
    cr_assert_null(img.rgb);
    cr_assert_eq(mem.used, before);
    mem.limit = 0;
    csg_world_free(w);
}
