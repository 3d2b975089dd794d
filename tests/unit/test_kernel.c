/* test_kernel.c - the geometry kernel: primitive intervals, booleans, inside/outside,
 * transforms and the coincident-face rule, on scenes built directly in the scene model. */
#include <criterion/criterion.h>

#include "csg.h"
#include "scene_fixture.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

TestSuite(kernel, .init = scene_setup, .fini = scene_teardown);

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

/* cylinder(h, r1, r2, center) */
static CsgNode *cylinder(double h, double r1, double r2, bool center)
{
    CsgNode *n = node(CSG_CYLINDER, 0, NULL);
    n->u.cylinder.h = h;
    n->u.cylinder.r1 = r1;
    n->u.cylinder.r2 = r2;
    n->u.cylinder.center = center;
    return n;
}

static CsgNode *cube(double x, double y, double z, bool center)
{
    CsgNode *n = node(CSG_CUBE, 0, NULL);
    n->u.cube.size[0] = x;
    n->u.cube.size[1] = y;
    n->u.cube.size[2] = z;
    n->u.cube.center = center;
    return n;
}

static CsgNode *xform(const double m[3][4], CsgNode *kid)
{
    CsgNode *n = node(CSG_TRANSFORM, 1, &kid);
    CsgMat4 *mm = csg_arena_alloc(&scene->arena, sizeof *mm);
    csg_mat4_identity(mm);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++)
            mm->m[i][j] = m[i][j];
    n->u.matrix = mm;
    return n;
}

static CsgNode *translate(double x, double y, double z, CsgNode *kid)
{
    const double m[3][4] = {{1, 0, 0, x}, {0, 1, 0, y}, {0, 0, 1, z}};
    return xform(m, kid);
}

static CsgNode *op2(CsgKind k, CsgNode *a, CsgNode *b)
{
    CsgNode *kids[2] = {a, b};
    return node(k, 2, kids);
}

static void set_root(CsgNode *n)
{
    scene->roots = csg_arena_alloc(&scene->arena, sizeof *scene->roots);
    scene->roots[0] = n;
    scene->count = 1;
}

/* Builds the world of the scene's root and shoots one ray; returns the world. */
static CsgWorld *world(void)
{
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    cr_assert_not_null(w);
    cr_assert_null(err);
    return w;
}

static CsgSpans shoot(CsgWorld *w, CsgScratch *s, double ox, double oy, double oz, double dx,
                      double dy, double dz)
{
    CsgRay r = {{ox, oy, oz}, {dx, dy, dz}};
    CsgSpans sp;
    cr_assert_eq(csg_world_spans(w, &r, s, NULL, &sp), 0);
    return sp;
}

Test(kernel, sphere_hits_and_normals)
{
    set_root(sphere(1));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgSpans sp = shoot(w, &s, -5, 0, 0, 1, 0, 0);
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.items[0].in.t, 4.0, 1e-12);
    cr_assert_float_eq(sp.items[0].out.t, 6.0, 1e-12);
    double p[3] = {-1, 0, 0}, n[3];
    csg_end_normal(&sp.items[0].in, p, n);
    cr_assert_float_eq(n[0], -1.0, 1e-12);
    sp = shoot(w, &s, -5, 2, 0, 1, 0, 0);
    cr_assert_eq(sp.count, 0, "a miss");
    sp = shoot(w, &s, -5, 1, 0, 1, 0, 0);
    cr_assert_eq(sp.count, 0, "a tangent ray encloses no volume");
    sp = shoot(w, &s, 0, 0, 0, 0, 0, 1);
    cr_assert_eq(sp.count, 1, "from inside: the interval starts behind the origin");
    cr_assert_float_eq(sp.items[0].in.t, -1.0, 1e-12);
    csg_scratch_fini(&s);
    csg_world_free(w);
}

Test(kernel, far_ray_has_no_cancellation)
{
    set_root(sphere(1));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgSpans sp = shoot(w, &s, -1e6, 0.3, 0, 1, 0, 0);
    cr_assert_eq(sp.count, 1);
    double x = sqrt(1 - 0.09);
    cr_assert(fabs(sp.items[0].in.t - (1e6 - x)) <= 1e-9 * 1e6);
    cr_assert(fabs(sp.items[0].out.t - (1e6 + x)) <= 1e-9 * 1e6);
    /* the hit point itself, to a few ulps of 1e6 */
    cr_assert(fabs((-1e6 + sp.items[0].in.t) - -x) < 1e-9, "hit point %.17g", -1e6 + sp.items[0].in.t);
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* Rays of an orthographic view whose pixel centres fall on a unit cylinder's silhouette (the
 * ortho example at 203x147): every one is a tangent, and rounding decides.  POV-Ray decides
 * them in its canonical frame of the cylinder (csg/prim.c pov_cyl_span), and these are its
 * answers, read from trace() in POV-Ray 3.7.0.10 for the same rays (whose directions it
 * makes unit by the reciprocal of the length first, as here).  A hit is a graze: an
 * interval of no length (or a sliver), which the first-hit query shows. */
Test(kernel, cylinder_tangent_rays_as_povray_decides_them)
{
    set_root(cylinder(4, 1, 1, true));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    static const double o[14][3] = {
        {4.7014948066398974, -7.0216680172953616, 6.5278710078186162},
        {4.7088817736398259, -7.030286145461945, 6.5069412679854839},
        {4.7162687406397552, -7.0389042736285292, 6.4860115281523525},
        {4.7236557076396837, -7.0475224017951126, 6.4650817883192211},
        {4.731042674639613, -7.0561405299616959, 6.4441520484860888},
        {4.7384296416395415, -7.0647586581282802, 6.4232223086529574},
        {4.7458166086394709, -7.0733767862948635, 6.402292568819826},
        {4.7532035756393993, -7.0819949144614469, 6.3813628289866937},
        {4.7605905426393278, -7.0906130426280312, 6.3604330891535623},
        {4.7679775096392571, -7.0992311707946145, 6.3395033493204309},
        {4.7753644766391856, -7.1078492989611979, 6.3185736094872986},
        {4.782751443639115, -7.1164674271277821, 6.2976438696541672},
        {4.7901384106390434, -7.1250855552943655, 6.2767141298210358},
        {4.7975253776389728, -7.1337036834609489, 6.2557843899879035},
    };
    const bool hit[14] = {1, 1, 0, 1, 1, 1, 1, 1, 1, 0, 1, 0, 0, 0};
    for (int i = 0; i < 14; i++) {
        double d[3] = {-0.57207755354735534, 0.66742381247191462, -0.47673129462279618};
        double k = 1.0 / sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        CsgRay r = {{o[i][0], o[i][1], o[i][2]}, {d[0] * k, d[1] * k, d[2] * k}};
        CsgEnd e;
        bool got = csg_world_first_hit(w, &r, 0.0, &s, NULL, &e);
        cr_assert_eq(got, hit[i], "ray %d: %s, as POV-Ray", i, hit[i] ? "a hit" : "a miss");
        CsgSpans sp;
        cr_assert_eq(csg_world_spans(w, &r, &s, NULL, &sp), 0);
        cr_assert_eq(sp.count, (size_t)hit[i]);
        if (got)
            cr_assert(sp.items[0].out.t - sp.items[0].in.t < 1e-6, "a graze, not a chord");
    }
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* Rays along y just outside the side of a cone standing on z (its big end, radius 2, at
 * z = -1, its tip at z = 1), at heights k / 21 and 1 to 16 ulps beyond the silhouette
 * x = 1 - z: a tangent in exact arithmetic rounds either way.  POV-Ray decides them in its
 * canonical frame of the cone (the tip at the origin, x^2 + y^2 = z^2), turned by acos(-1)
 * here, whose sine is not 0 (csg/prim.c pov_cyl_span); these are its answers, read from
 * trace() in POV-Ray 3.7.0.10 for the same rays: 65 hits, 5 misses (the world-space test,
 * by exact geometry, misses them all). */
Test(kernel, cone_tangent_rays_as_povray_decides_them)
{
    set_root(cylinder(2, 2, 0, true));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    static const char *const hit[14] = {"11110", "11111", "11111", "11100", "11111",
                                        "11111", "11110", "11111", "11111", "11111",
                                        "11110", "11111", "11111", "11111"};
    int hits = 0, misses = 0;
    for (int j = 0; j < 14; j++) {
        double z = (-20 + 3 * j) / 21.0, x = 1.0 - z;
        for (int u = 0, n = 1; u < 5; u++, n *= 2) {
            double xo = x;
            for (int i = 0; i < n; i++)
                xo = nextafter(xo, INFINITY);
            CsgRay r = {{xo, -10, z}, {0, 1, 0}};
            CsgEnd e;
            bool got = csg_world_first_hit(w, &r, 0.0, &s, NULL, &e), want = hit[j][u] == '1';
            cr_assert_eq(got, want, "z %d/21, %d ulps out: %s, as POV-Ray", -20 + 3 * j, n,
                         want ? "a hit" : "a miss");
            hits += want;
            misses += !want;
        }
    }
    cr_assert(hits > 0 && misses > 0);
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* POV-Ray tests its top-level objects (boxes, spheres, planes and polynomials aside)
 * against their single-precision bounding boxes first, and a ray with no x direction whose
 * origin lies on an x face of that box meets 0 * inf = NaN there and misses the object; on
 * a y or z face the NaN changes nothing.  After csg_world_pov_bounding the kernel's first
 * hits and shadow tests do the same, for a cylinder and for a difference of a box (whose
 * box is the box's); before it, as for the language's queries, the rays hit. */
Test(kernel, povray_bounding_box_test_of_objects)
{
    CsgNode *c = cylinder(2, 1, 1, true);
    CsgNode *d = op2(CSG_DIFFERENCE, translate(3, 0, -1, cube(2, 2, 2, false)),
                     translate(4, 0.5, 0, sphere(0.5)));
    CsgNode *kids[2] = {c, d};
    /* rays along y on the cylinder's x face (tangent: a hit by POV-Ray's arithmetic), on
     * the box's x face and on its z face; then along x on the cylinder's y face */
    static const double o[4][3] = {{-1, -10, 0}, {3, -10, 0.5}, {3.5, -10, -1}, {-10, -1, 0}};
    static const double dir[4][3] = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {1, 0, 0}};
    static const bool pov[4] = {false, false, true, true};
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    for (int pass = 0; pass < 2; pass++) {
        set_root(node(CSG_UNION, 2, kids));
        CsgWorld *w = world();
        if (pass)
            csg_world_pov_bounding(w, 1);
        for (int i = 0; i < 4; i++) {
            CsgRay r = {{o[i][0], o[i][1], o[i][2]}, {dir[i][0], dir[i][1], dir[i][2]}};
            CsgEnd e;
            bool want = pass ? pov[i] : true;
            cr_assert_eq(csg_world_first_hit(w, &r, 1e-4, &s, NULL, &e), want,
                         "pass %d ray %d: %s", pass, i, want ? "a hit" : "a miss");
            cr_assert_eq(csg_world_occluded(w, &r, 1e-3, 100, &s, NULL), want,
                         "pass %d ray %d: shadow", pass, i);
        }
        csg_world_free(w);
    }
    csg_scratch_fini(&s);
}

Test(kernel, cylinder_parallel_to_axis)
{
    set_root(cylinder(2, 1, 1, false));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgSpans sp = shoot(w, &s, 0.5, 0, -5, 0, 0, 1);
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.items[0].in.t, 5.0, 1e-12);
    cr_assert_float_eq(sp.items[0].out.t, 7.0, 1e-12);
    cr_assert_eq(sp.items[0].in.surface, 1, "enters through the bottom cap");
    sp = shoot(w, &s, 1.5, 0, -5, 0, 0, 1);
    cr_assert_eq(sp.count, 0, "parallel outside");
    sp = shoot(w, &s, -5, 0, 1, 1, 0, 0);
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.items[0].in.t, 4.0, 1e-12);
    csg_scratch_fini(&s);
    csg_world_free(w);
}

Test(kernel, difference_flips_the_cut_normal)
{
    set_root(op2(CSG_DIFFERENCE, cube(2, 2, 2, true), sphere(0.5)));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgSpans sp = shoot(w, &s, -5, 0, 0, 1, 0, 0);
    cr_assert_eq(sp.count, 2);
    cr_assert_float_eq(sp.items[0].out.t, 4.5, 1e-12);
    cr_assert_eq(sp.items[0].out.flip, 1);
    double p[3] = {-0.5, 0, 0}, n[3];
    csg_end_normal(&sp.items[0].out, p, n);
    cr_assert_float_eq(n[0], 1.0, 1e-12, "the cavity's wall faces into the cavity");
    double in[3] = {-0.75, 0, 0}, hole[3] = {0, 0, 0};
    cr_assert(csg_world_inside(w, in));
    cr_assert_not(csg_world_inside(w, hole));
    csg_scratch_fini(&s);
    csg_world_free(w);
}

Test(kernel, flush_faces_leave_no_sliver)
{
    /* a unit cube minus a cube sharing its x and y faces, from z = 0.5 up */
    set_root(op2(CSG_DIFFERENCE, cube(1, 1, 1, false), translate(0, 0, 0.5, cube(1, 1, 1, false))));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    for (int i = 0; i < 100; i++) {
        double y = 0.005 + 0.0099 * i;
        CsgSpans sp = shoot(w, &s, -1, y, 0.75, 1, 1e-3, 0);
        cr_assert_eq(sp.count, 0, "removed part at y=%g", y);
        sp = shoot(w, &s, -1, y, 0.25, 1, 0, 0);
        cr_assert_eq(sp.count, 1);
    }
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* Rays through a box's edges follow POV-Ray 3.7's box (csg/prim.c box_spans): a ray that
 * only touches an edge hits it, on the face it leaves by; where two faces' times lie within
 * CSG_EPS_BOX_EDGE, the time stays the first axis's and the face is the one the ray runs
 * more along. */
Test(kernel, box_edges_follow_povray)
{
    set_root(cube(1, 1, 1, false));
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    double n[3];
    /* x = 1 - t, y = t - 1: inside x for t <= 1, inside y for t >= 1: a touch at t = 1 */
    CsgSpans sp = shoot(w, &s, 1, -1, 0.5, -1, 1, 1e-3);  /* no zero component */
    cr_assert_eq(sp.count, 1, "a touch at an edge is a hit");
    cr_assert_eq(sp.items[0].in.t, 1.0);
    cr_assert_eq(sp.items[0].out.t, 1.0);
    double p[3] = {0, 0, 0.5};
    csg_end_normal(&sp.items[0].in, p, n);
    cr_assert(n[0] == -1.0 && n[1] == 0.0, "the face it leaves by, x = 0: %g %g", n[0], n[1]);
    /* x enters at t = 1, y 1e-7 later: the time is x's, the face y's (|d_y| > |d_x|) */
    sp = shoot(w, &s, -1, -2 - 2e-7, 0.5, 1, 2, 1e-3);
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.items[0].in.t, 1.0, 1e-15);
    csg_end_normal(&sp.items[0].in, p, n);
    cr_assert(n[0] == 0.0 && n[1] == -1.0, "the face of the larger component: %g %g", n[0], n[1]);
    /* 1e-5 apart, beyond the band: the later time and its face, as any slab test */
    sp = shoot(w, &s, -1, -2 - 2e-5, 0.5, 1, 2, 1e-3);
    cr_assert_float_eq(sp.items[0].in.t, 1 + 1e-5, 1e-12);
    csg_scratch_fini(&s);
    csg_world_free(w);
}

Test(kernel, mirror_keeps_inside)
{
    const double m[3][4] = {{-1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    set_root(xform(m, translate(3, 0, 0, sphere(1))));
    CsgWorld *w = world();
    double p[3] = {-3, 0, 0}, q[3] = {3, 0, 0};
    cr_assert(csg_world_inside(w, p));
    cr_assert_not(csg_world_inside(w, q));
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgSpans sp = shoot(w, &s, -10, 0, 0, 1, 0, 0);
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.items[0].in.t, 6.0, 1e-12);
    double x[3] = {-4, 0, 0}, n[3];
    csg_end_normal(&sp.items[0].in, x, n);
    cr_assert_float_eq(n[0], -1.0, 1e-12, "outward normal after a mirror");
    csg_scratch_fini(&s);
    csg_world_free(w);
}

Test(kernel, half_space_is_unbounded)
{
    CsgNode *p = node(CSG_PLANE, 0, NULL);
    p->u.plane.n[2] = 1;
    set_root(p);
    CsgWorld *w = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgSpans sp = shoot(w, &s, 0, 0, 5, 0, 0, -1);
    cr_assert_eq(sp.count, 1);
    cr_assert_float_eq(sp.items[0].in.t, 5.0, 1e-12);
    cr_assert(isinf(sp.items[0].out.t));
    CsgBox b = csg_world_bounds(w);
    cr_assert(isinf(b.hi[0]));
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* ---- properties over random trees ------------------------------------------------------ */

static double rnd(unsigned *seed) { return (double)rand_r(seed) / RAND_MAX; }

/* Random draws are made one statement at a time: the order in which C evaluates function
 * arguments and initialisers is unspecified, and gcc and clang differ. */
static CsgNode *random_prim(unsigned *seed)
{
    CsgNode *n;
    double u[5];
    int kind = rand_r(seed) % 5, flag = rand_r(seed) % 2;
    /* half the primitives are placed by a quarter turn and a uniform scale, so spheres, boxes
     * and axis-standing cylinders take the kernel's fast paths (PK_SPHERE, PK_BOX, PK_AXIS)
     * and meet the general ones in the same trees */
    int axial = rand_r(seed) % 2;
    for (int i = 0; i < 5; i++)
        u[i] = rnd(seed);
    switch (kind) {
    case 0: n = sphere(0.3 + u[0]); break;
    case 1: n = cube(0.3 + u[0], 0.3 + u[1], 0.3 + u[2], flag); break;
    case 2:
        n = node(CSG_CYLINDER, 0, NULL);
        n->u.cylinder.h = 0.5 + u[0];
        n->u.cylinder.r1 = 0.2 + u[1];
        n->u.cylinder.r2 = u[2];
        n->u.cylinder.center = true;
        break;
    case 3:
        n = node(CSG_ELLIPSOID, 0, NULL);
        for (int i = 0; i < 3; i++)
            n->u.ellipsoid.r[i] = 0.2 + u[i];
        break;
    default:  /* a half-space: unbounded, so -inf and +inf ends meet the booleans */
        n = node(CSG_PLANE, 0, NULL);
        n->u.plane.n[0] = u[0] - 0.5;
        n->u.plane.n[1] = u[1] - 0.5;
        n->u.plane.n[2] = u[2] + 0.1;
        n->u.plane.d = u[3] - 0.5;
        break;
    }
    double a = u[3] * 6.283, c = cos(a), s = sin(a), k = 0.5 + u[4], ky = 1, kz = 1;
    if (axial) {
        static const double cs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
        int q = (int)(u[3] * 4) % 4;
        c = cs[q][0] * k;
        s = cs[q][1] * k;
        ky = kz = k;
        k = 1;
    }
    double t[3];
    for (int i = 0; i < 3; i++)
        t[i] = rnd(seed) - 0.5;
    int mirror = rand_r(seed) % 2;
    const double m[3][4] = {{c * k, -s, 0, t[0]}, {s, c * ky, 0, t[1]},
                            {0, 0, mirror ? -kz : kz, t[2]}};
    return xform(m, n);
}

/* A random CSG tree of the given depth at most over leaves from leaf. */
static CsgNode *tree_of(unsigned *seed, int depth, CsgNode *(*leaf)(unsigned *))
{
    if (depth == 0 || rand_r(seed) % 4 == 0)
        return leaf(seed);
    static const CsgKind ops[] = {CSG_UNION, CSG_INTERSECTION, CSG_DIFFERENCE};
    CsgKind op = ops[rand_r(seed) % 3];
    CsgNode *a = tree_of(seed, depth - 1, leaf);
    CsgNode *b = tree_of(seed, depth - 1, leaf);
    return op2(op, a, b);
}

static CsgNode *random_tree(unsigned *seed, int depth)
{
    return tree_of(seed, depth, random_prim);
}

static void random_ray(unsigned *seed, CsgRay *r)
{
    for (int i = 0; i < 3; i++) {
        r->o[i] = 4 * rnd(seed) - 2;
        r->d[i] = 2 * rnd(seed) - 1;
    }
    int zero = rand_r(seed) % 8;  /* a quarter of the rays run parallel to an axis plane */
    if (zero < 3)
        r->d[zero] = 0;
    if (zero == 0)
        r->d[1] = 0;
}

Test(kernel, random_trees_are_consistent)
{
    unsigned seed = 12345;
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    for (int tree = 0; tree < 200; tree++) {
        set_root(random_tree(&seed, 4));
        CsgWorld *w = world();
        for (int k = 0; k < 50; k++) {
            CsgRay r;
            random_ray(&seed, &r);
            CsgSpans sp;
            cr_assert_eq(csg_world_spans(w, &r, &s, NULL, &sp), 0);
            for (size_t i = 0; i < sp.count; i++) {
                const CsgInterval *iv = &sp.items[i];
                cr_assert(iv->in.t < iv->out.t ||
                              (iv->in.t == iv->out.t && iv->in.prim == iv->out.prim),
                          "ordered (ends equal only for a graze of one primitive)");
                if (i + 1 < sp.count)
                    cr_assert(iv->out.t < sp.items[i + 1].in.t, "disjoint");
                if (isinf(iv->in.t) || isinf(iv->out.t))
                    continue;
                double t = (iv->in.t + iv->out.t) / 2, p[3];
                for (int j = 0; j < 3; j++)
                    p[j] = r.o[j] + t * r.d[j];
                if (iv->out.t - iv->in.t > 1e-6)
                    cr_assert(csg_world_inside(w, p), "tree %d ray %d: interval midpoint inside",
                              tree, k);
                if (i + 1 < sp.count && sp.items[i + 1].in.t - iv->out.t > 1e-6) {
                    double g = (iv->out.t + sp.items[i + 1].in.t) / 2;
                    for (int j = 0; j < 3; j++)
                        p[j] = r.o[j] + g * r.d[j];
                    cr_assert_not(csg_world_inside(w, p), "gap midpoint outside");
                }
            }
        }
        csg_world_free(w);
    }
    csg_scratch_fini(&s);
}

Test(kernel, self_booleans)
{
    unsigned seed = 777;
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    for (int tree = 0; tree < 100; tree++) {
        CsgNode *a = random_tree(&seed, 3);
        static const CsgKind ops[] = {CSG_UNION, CSG_INTERSECTION, CSG_DIFFERENCE};
        CsgNode *roots[4] = {a, op2(ops[0], a, a), op2(ops[1], a, a), op2(ops[2], a, a)};
        CsgWorld *w[4];
        for (int i = 0; i < 4; i++) {
            set_root(roots[i]);
            w[i] = world();
        }
        for (int k = 0; k < 30; k++) {
            CsgRay r;
            random_ray(&seed, &r);
            /* the scratch is reused by each query: keep A's ends as numbers */
            CsgSpans base;
            csg_world_spans(w[0], &r, &s, NULL, &base);
            size_t n = base.count;
            double ends[64];
            for (size_t i = 0; i < n && i < 32; i++) {
                ends[2 * i] = base.items[i].in.t;
                ends[2 * i + 1] = base.items[i].out.t;
            }
            for (int j = 1; j < 3; j++) {
                CsgSpans o;
                csg_world_spans(w[j], &r, &s, NULL, &o);
                cr_assert_eq(o.count, n, "A op A = A");
                for (size_t i = 0; i < n && i < 32; i++) {
                    cr_assert_eq(o.items[i].in.t, ends[2 * i]);
                    cr_assert_eq(o.items[i].out.t, ends[2 * i + 1]);
                }
            }
            CsgSpans d;
            csg_world_spans(w[3], &r, &s, NULL, &d);
            cr_assert_eq(d.count, 0, "A - A is empty");
        }
        for (int i = 0; i < 4; i++)
            csg_world_free(w[i]);
    }
    csg_scratch_fini(&s);
}

/* ---- the BVH, re-shooting, De Morgan --------------------------------------------------- */

/* The first hit past tmin of POV-Ray's union of the worlds alone[0..n): the nearest visible
 * end of any one of them (of equal ones, the first). */
static bool first_hit_alone(CsgWorld *const *alone, int n, const CsgRay *r, double tmin,
                            CsgScratch *s, CsgEnd *hit)
{
    bool got = false;
    for (int i = 0; i < n; i++) {
        CsgEnd e;
        if (csg_world_first_hit(alone[i], r, tmin, s, NULL, &e) && (!got || e.t < hit->t)) {
            *hit = e;
            got = true;
        }
    }
    return got;
}

/* n random spheres: as one flat union (built with a BVH), and as a chain of two-kid unions
 * (scanned without one).  Both must give the same intervals to the bit. */
Test(kernel, bvh_matches_brute_force)
{
    unsigned seed = 99;
    enum { N = 600 };
    CsgNode *flat[N];
    for (int i = 0; i < N; i++) {
        double x = 20 * rnd(&seed) - 10, y = 20 * rnd(&seed) - 10, z = 20 * rnd(&seed) - 10;
        flat[i] = translate(x, y, z, sphere(0.2 + 0.5 * rnd(&seed)));
    }
    set_root(node(CSG_UNION, N, flat));
    CsgWorld *wb = world();
    /* the reference: a chain of two-kid unions, each under an intersection with a cube that
     * holds everything (the same set), so the kernel cannot flatten the unions into one
     * with a BVH: every ray is evaluated against every sphere in turn */
    CsgNode *chain = flat[0];
    for (int i = 1; i < N; i++)
        chain = op2(CSG_UNION, flat[i], op2(CSG_INTERSECTION, chain, cube(100, 100, 100, true)));
    set_root(chain);
    CsgWorld *wc = world();
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgStats sb = {0}, sc = {0};
    for (int k = 0; k < 2000; k++) {
        CsgRay r;
        for (int i = 0; i < 3; i++) {
            r.o[i] = 30 * rnd(&seed) - 15;
            r.d[i] = 2 * rnd(&seed) - 1;
        }
        CsgSpans a, b;
        cr_assert_eq(csg_world_spans(wb, &r, &s, &sb, &a), 0);
        double ends[4 * N];
        size_t na = a.count;
        for (size_t i = 0; i < na; i++) {
            ends[2 * i] = a.items[i].in.t;
            ends[2 * i + 1] = a.items[i].out.t;
        }
        cr_assert_eq(csg_world_spans(wc, &r, &s, &sc, &b), 0);
        cr_assert_eq(b.count, na, "ray %d", k);
        for (size_t i = 0; i < na; i++) {
            cr_assert_eq(b.items[i].in.t, ends[2 * i]);
            cr_assert_eq(b.items[i].out.t, ends[2 * i + 1]);
        }
    }
    /* pruning: a ray meets few of the 600 spheres' leaves (spheres are tested without their
     * own box, so the count is of spheres in the leaves the ray crosses) */
    cr_assert_lt(sb.prim_tests, 2000u * N / 20, "the BVH prunes: %llu sphere tests",
                 (unsigned long long)sb.prim_tests);
    /* unions of unions (three loops of 200, as a script's nested for loops give) are
     * flattened into the same single union: the same BVH, so the same tests, ray for ray */
    CsgNode *thirds[3];
    for (int j = 0; j < 3; j++)
        thirds[j] = node(CSG_UNION, N / 3, flat + j * (N / 3));
    set_root(node(CSG_UNION, 3, thirds));
    CsgWorld *wn = world();
    unsigned seed2 = 5;
    for (int k = 0; k < 500; k++) {
        CsgRay r;
        for (int i = 0; i < 3; i++) {
            r.o[i] = 30 * rnd(&seed2) - 15;
            r.d[i] = 2 * rnd(&seed2) - 1;
        }
        CsgStats s1 = {0}, s2 = {0};
        CsgEnd h1, h2;
        bool g1 = csg_world_first_hit(wb, &r, 0.0, &s, &s1, &h1);
        bool g2 = csg_world_first_hit(wn, &r, 0.0, &s, &s2, &h2);
        cr_assert_eq(g1, g2);
        if (g1)
            cr_assert_eq(h1.t, h2.t);
        cr_assert_eq(s1.prim_tests, s2.prim_tests, "ray %d: nested unions walk one BVH", k);
        cr_assert_eq(s1.box_tests, s2.box_tests, "ray %d", k);
    }
    csg_world_free(wn);
    /* the front-to-back first hit is the nearest end of any one sphere (POV-Ray's union: a
     * ray starting inside a sphere sees the surfaces of those it overlaps), and the
     * early-out shadow test agrees with the full lists */
    CsgWorld *alone[N];
    for (int i = 0; i < N; i++) {
        set_root(flat[i]);
        alone[i] = world();
    }
    CsgStats fb = {0}, fc = {0};
    int inside = 0, swallowed = 0;  /* rays starting inside; of those, ends the merge hides */
    for (int k = 0; k < 2000; k++) {
        CsgRay r;
        for (int i = 0; i < 3; i++)
            r.o[i] = 30 * rnd(&seed) - 15;
        for (int i = 0; i < 3; i++)
            r.d[i] = 2 * rnd(&seed) - 1;
        double tmin = rnd(&seed), tmax = 5 + 20 * rnd(&seed);
        CsgEnd hb, hc, ha;
        bool gb = csg_world_first_hit(wb, &r, tmin, &s, &fb, &hb);
        bool gc = csg_world_first_hit(wc, &r, tmin, &s, &fc, &hc);
        bool ga = first_hit_alone(alone, N, &r, tmin, &s, &ha);
        cr_assert_eq(gb, ga, "ray %d: hit or miss", k);
        double at[3];
        for (int i = 0; i < 3; i++)
            at[i] = r.o[i] + tmin * r.d[i];
        bool in = csg_world_inside(wb, at);
        inside += in;
        if (!in)  /* from outside, the merged chain's first hit is the same */
            cr_assert(gb == gc && (!gb || hc.t == hb.t), "ray %d: from outside", k);
        else
            swallowed += gb && (!gc || hc.t != hb.t);
        if (gb) {
            cr_assert_eq(hb.t, ha.t, "ray %d: %.17g vs %.17g", k, hb.t, ha.t);
            /* object ids follow build order, which differs; the surfaces must not */
            double p[3], nb[3], na[3];
            for (int i = 0; i < 3; i++)
                p[i] = r.o[i] + hb.t * r.d[i];
            csg_end_normal(&hb, p, nb);
            csg_end_normal(&ha, p, na);
            for (int i = 0; i < 3; i++)
                cr_assert_eq(nb[i], na[i]);
        }
        cr_assert_eq(csg_world_occluded(wb, &r, tmin, tmax, &s, NULL),
                     csg_world_occluded(wc, &r, tmin, tmax, &s, NULL), "ray %d: shadow", k);
    }
    cr_assert_gt(inside, 20, "rays starting inside: %d", inside);
    cr_assert_gt(swallowed, 0, "no first hit inside the merge was checked");
    cr_assert_lt(fb.prim_tests * 2, fc.prim_tests, "front to back tests fewer primitives");
    cr_assert_lt(sb.box_tests * 5, sc.box_tests, "the BVH tests far fewer boxes");
    for (int i = 0; i < N; i++)
        csg_world_free(alone[i]);
    csg_scratch_fini(&s);
    csg_world_free(wb);
    csg_world_free(wc);
}

/* Every end of l with |t| below lim, in order: the comparable part of two lists whose
 * unbounded solids were clipped differently far away. */
static size_t near_ends(CsgSpans l, double lim, double *out)
{
    size_t n = 0;
    for (size_t i = 0; i < l.count; i++) {
        if (fabs(l.items[i].in.t) < lim)
            out[n++] = l.items[i].in.t;
        if (fabs(l.items[i].out.t) < lim)
            out[n++] = l.items[i].out.t;
    }
    return n;
}

/* random_prim without its half-spaces. */
static CsgNode *bounded_prim(unsigned *seed)
{
    for (;;) {
        CsgNode *n = random_prim(seed);
        if (n->children[0]->kind != CSG_PLANE)
            return n;
    }
}

/* random_tree over bounded_prim. */
static CsgNode *bounded_tree(unsigned *seed, int depth)
{
    return tree_of(seed, depth, bounded_prim);
}

static CsgNode *half_space(double nx, double ny, double nz, double d)
{
    CsgNode *p = node(CSG_PLANE, 0, NULL);
    p->u.plane.n[0] = nx;
    p->u.plane.n[1] = ny;
    p->u.plane.n[2] = nz;
    p->u.plane.d = d;
    return p;
}

/* The 4-wide BVH walks against brute force on mixed unions: spheres (tested from the BVH's
 * copy), random CSG trees of every primitive kind (boxes, quadrics, differences, nested
 * unions that flatten into the top one), unbounded half-spaces (kept out of the tree), with
 * a quarter of the rays parallel to an axis plane (the careful box test) and rays starting
 * inside solids.  The reference is a chain of two-kid unions, each clipped by a cube far
 * larger than the region the rays look at, so nothing flattens into a BVH; hits and ends
 * past that region are where the clipping shows, and are left out. */
Test(kernel, wide_bvh_matches_brute_force_on_mixed_unions)
{
    unsigned seed = 2027;
    enum { N = 240, SCENES = 4, RAYS = 600 };
    const double far = 1e3;  /* the cube is 2e4 wide: inside this, the sets agree */
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    int hits = 0, blocked = 0;
    for (int sc = 0; sc < SCENES; sc++) {
        CsgNode *flat[N];
        for (int i = 0; i < N; i++) {
            double x = 24 * rnd(&seed) - 12, y = 24 * rnd(&seed) - 12;
            double z = 24 * rnd(&seed) - 12;
            CsgNode *k = rand_r(&seed) % 2 ? sphere(0.2 + 0.6 * rnd(&seed))
                                           : bounded_tree(&seed, 2);
            flat[i] = translate(x, y, z, k);
        }
        /* two unbounded kids: a floor, and a wall with a hole (not a primitive) */
        flat[0] = half_space(0.1 * sc, 0, 1, -13);
        flat[1] = op2(CSG_DIFFERENCE, half_space(1, 0.2, 0, -13 + sc),
                      translate(-13 + sc, 0, 0, sphere(3)));
        set_root(node(CSG_UNION, N, flat));
        CsgWorld *wb = world();
        CsgNode *chain = flat[0];
        for (int i = 1; i < N; i++)
            chain = op2(CSG_UNION, flat[i],
                        op2(CSG_INTERSECTION, chain, cube(2e4, 2e4, 2e4, true)));
        set_root(chain);
        CsgWorld *wc = world();
        /* a shadow ray is blocked by any top-level solid's surface, even one inside another
         * solid (POV-Ray's union keeps them all): its reference is each kid alone */
        CsgWorld *alone[N];
        for (int i = 0; i < N; i++) {
            set_root(flat[i]);
            alone[i] = world();
        }
        for (int k = 0; k < RAYS; k++) {
            CsgRay r;
            random_ray(&seed, &r);
            for (int i = 0; i < 3; i++)
                r.o[i] *= 8;  /* -16 .. 16: outside the cloud and inside it */
            double tmin = k % 3 ? 0.0 : rnd(&seed), tmax = 3 + 30 * rnd(&seed);
            /* the first hit's reference is each kid alone too (POV-Ray's union: a ray
             * starting inside a solid sees the surfaces of those it overlaps) */
            CsgEnd hb, hc;
            bool gb = csg_world_first_hit(wb, &r, tmin, &s, NULL, &hb);
            bool gc = first_hit_alone(alone, N, &r, tmin, &s, &hc);
            gb = gb && fabs(hb.t) < far;
            gc = gc && fabs(hc.t) < far;
            cr_assert_eq(gb, gc, "scene %d ray %d: hit or miss", sc, k);
            if (gb) {
                cr_assert_eq(hb.t, hc.t, "scene %d ray %d: %.17g vs %.17g", sc, k, hb.t, hc.t);
                /* the worlds are built apart: the same primitive is two copies, so its
                 * surface is compared by index and normal */
                cr_assert_eq(hb.surface, hc.surface, "scene %d ray %d: surface", sc, k);
                double p[3], nb[3], nc[3];
                for (int i = 0; i < 3; i++)
                    p[i] = r.o[i] + hb.t * r.d[i];
                csg_end_normal(&hb, p, nb);
                csg_end_normal(&hc, p, nc);
                for (int i = 0; i < 3; i++)
                    cr_assert_eq(nb[i], nc[i], "scene %d ray %d: normal", sc, k);
                hits++;
            }
            bool ob = csg_world_occluded(wb, &r, tmin, tmax, &s, NULL), oc = false;
            for (int i = 0; i < N && !oc; i++)
                oc = csg_world_occluded(alone[i], &r, tmin, tmax, &s, NULL);
            cr_assert_eq(ob, oc, "scene %d ray %d: shadow", sc, k);
            blocked += ob;
            CsgSpans a, b;
            cr_assert_eq(csg_world_spans(wb, &r, &s, NULL, &a), 0);
            double ea[4 * N], eb[4 * N];
            size_t na = near_ends(a, far, ea);
            cr_assert_eq(csg_world_spans(wc, &r, &s, NULL, &b), 0);
            size_t nb = near_ends(b, far, eb);
            cr_assert_eq(na, nb, "scene %d ray %d: ends", sc, k);
            for (size_t i = 0; i < na; i++)
                cr_assert_eq(ea[i], eb[i], "scene %d ray %d: end %zu", sc, k, i);
        }
        csg_world_free(wb);
        csg_world_free(wc);
        for (int i = 0; i < N; i++)
            csg_world_free(alone[i]);
    }
    cr_assert_gt(hits, SCENES * RAYS / 5, "only %d hits", hits);
    cr_assert_gt(blocked, SCENES * RAYS / 10, "only %d shadow rays blocked", blocked);
    csg_scratch_fini(&s);
}

/* The scratches of a packet of four rays: s4[0] is *s, s4[1 .. 3] are more[0 .. 2].  s NULL
 * leaves *s and s4[0] as they are (only the three others made anew). */
static void scratch4_init(CsgScratch *s, CsgScratch more[3], CsgScratch *s4[4])
{
    if (s) {
        csg_scratch_init(s, &mem);
        s4[0] = s;
    }
    for (int i = 0; i < 3; i++) {
        csg_scratch_init(&more[i], &mem);
        s4[i + 1] = &more[i];
    }
}

/* Frees what scratch4_init made (s NULL: only more). */
static void scratch4_fini(CsgScratch *s, CsgScratch more[3])
{
    if (s)
        csg_scratch_fini(s);
    for (int i = 0; i < 3; i++)
        csg_scratch_fini(&more[i]);
}

/* A beam of neighbouring rays, as a tile's camera rays are: from eye (perspective) or from a
 * rectangle of origins around eye (parallel), about the unit direction c with the unit axes
 * u, v across it, half-widths a and b (directions for perspective, world units for
 * parallel). */
typedef struct Beam {
    bool parallel;
    double eye[3], c[3], u[3], v[3], a, b;
} Beam;

static void cross3(const double x[3], const double y[3], double out[3])
{
    out[0] = x[1] * y[2] - x[2] * y[1];
    out[1] = x[2] * y[0] - x[0] * y[2];
    out[2] = x[0] * y[1] - x[1] * y[0];
}

static double dot3(const double x[3], const double y[3])
{
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2];
}

/* The beam's ray through (s, t) in [-1, 1]^2. */
static void beam_ray(const Beam *b, double s, double t, CsgRay *r)
{
    for (int i = 0; i < 3; i++) {
        if (b->parallel) {
            r->o[i] = b->eye[i] + s * b->a * b->u[i] + t * b->b * b->v[i];
            r->d[i] = b->c[i];
        } else {
            r->o[i] = b->eye[i];
            r->d[i] = b->c[i] + s * b->a * b->u[i] + t * b->b * b->v[i];
        }
    }
}

static void random_beam(unsigned *seed, bool parallel, double width, Beam *b)
{
    b->parallel = parallel;
    for (int i = 0; i < 3; i++)
        b->eye[i] = 40 * rnd(seed) - 20;  /* outside the cloud and inside it */
    double t[3] = {0.3, 0.5, 0.8}, len;
    do {  /* towards a point of the cloud */
        for (int i = 0; i < 3; i++) {
            double x = 16 * rnd(seed) - 8;
            b->c[i] = x - b->eye[i];
        }
        len = sqrt(dot3(b->c, b->c));
    } while (len < 1);
    for (int i = 0; i < 3; i++)
        b->c[i] /= len;
    cross3(b->c, t, b->u);
    len = sqrt(dot3(b->u, b->u));
    for (int i = 0; i < 3; i++)
        b->u[i] /= len;
    cross3(b->c, b->u, b->v);
    double a = width * (0.2 + rnd(seed));
    b->a = a;
    b->b = width * (0.2 + rnd(seed));
}

/* Two ends are the same to the bit: the same primitive, surface and side. */
static void assert_same_end(const CsgEnd *x, const CsgEnd *y, int scene_no, int k)
{
    cr_assert(!memcmp(&x->t, &y->t, sizeof x->t), "scene %d ray %d: %.17g vs %.17g", scene_no,
              k, x->t, y->t);
    cr_assert_eq(x->prim, y->prim, "scene %d ray %d: primitive", scene_no, k);
    cr_assert_eq(x->surface, y->surface, "scene %d ray %d: surface", scene_no, k);
    cr_assert_eq(x->flip, y->flip, "scene %d ray %d: side", scene_no, k);
}

/* The scene's root: a union of n solids in [-12, 12]^3, spheres and random CSG trees, every
 * seventh a copy of the one before (the same surfaces twice), and two unbounded kids (a
 * floor, and a wall with a hole), moved by variant. */
static void set_mixed_union(unsigned *seed, int variant, int n)
{
    CsgNode **flat = csg_arena_alloc(&scene->arena, (size_t)n * sizeof *flat);
    for (int i = 0; i < n; i++) {
        if (i >= 2 && i % 7 == 0) {
            flat[i] = flat[i - 1];
            continue;
        }
        double x = 24 * rnd(seed) - 12, y = 24 * rnd(seed) - 12;
        double z = 24 * rnd(seed) - 12;
        CsgNode *k = rand_r(seed) % 2 ? sphere(0.2 + 0.6 * rnd(seed)) : bounded_tree(seed, 2);
        flat[i] = translate(x, y, z, k);
    }
    flat[0] = half_space(0.1 * variant, 0, 1, -13);
    flat[1] = op2(CSG_DIFFERENCE, half_space(1, 0.2, 0, -13 + variant),
                  translate(-13 + variant, 0, 0, sphere(3)));
    set_root(node(CSG_UNION, (size_t)n, flat));
}

/* A packet of four neighbouring rays of beam b around (u0, t0); variant k makes every fifth
 * packet hold a ray along an axis plane and every seventh a ray into another octant (true
 * for the others, which can walk together). */
static bool beam_packet(const Beam *b, double u0, double t0, int k, CsgRay r4[4])
{
    for (int i = 0; i < 4; i++)
        beam_ray(b, fmax(-1, fmin(1, u0 + 0.01 * i)), t0, &r4[i]);
    if (k % 5 == 4) {
        r4[2].d[k % 3] = 0;
        return false;
    }
    if (k % 7 == 6) {
        for (int i = 0; i < 3; i++)
            r4[1].d[i] = -r4[1].d[i];
        return false;
    }
    return true;
}

/* Four rays at once answer as one at a time, to the bit and with the same primitive, and add
 * up the same counters: on mixed unions with duplicated solids (ties that only the walk's
 * order settles) and unbounded kids, for neighbouring rays of perspective and parallel
 * beams (which walk together), and for packets with a ray along an axis plane or into
 * another octant (traced one by one).  Out of memory, a ray's own scratch is marked failed
 * and its answer is a miss, and the other rays are still right. */
Test(kernel, four_rays_at_once_match_one_at_a_time)
{
    unsigned seed = 4242;
    enum { N = 600, SCENES = 3, BEAMS = 40, PACKETS = 20 };
    CsgScratch s, more[3], *s4[4];
    scratch4_init(&s, more, s4);
    int hits = 0, together = 0;
    for (int sc = 0; sc < SCENES; sc++) {
        set_mixed_union(&seed, sc, N);
        CsgWorld *w = world();
        for (int bi = 0; bi < BEAMS; bi++) {
            Beam b;
            random_beam(&seed, bi % 4 == 3, bi % 4 == 3 ? 0.5 : 0.02, &b);
            for (int k = 0; k < PACKETS; k++) {
                CsgRay r4[4];
                double u0 = 2 * rnd(&seed) - 1, t0 = 2 * rnd(&seed) - 1;
                together += beam_packet(&b, u0, t0, k, r4);
                double tmin = k % 3 ? 1e-6 : 0.5 * rnd(&seed);
                CsgStats st4 = {0}, st1 = {0};
                CsgEnd h4[4], h1;
                bool g4[4];
                csg_world_first_hit4(w, r4, tmin, s4, &st4, h4, g4);
                for (int i = 0; i < 4; i++) {
                    bool g1 = csg_world_first_hit(w, &r4[i], tmin, &s, &st1, &h1);
                    cr_assert_eq(g4[i], g1, "scene %d beam %d packet %d ray %d", sc, bi, k, i);
                    if (g1) {
                        assert_same_end(&h4[i], &h1, sc, k);
                        hits++;
                    }
                }
                cr_assert_eq(st4.rays, st1.rays);
                cr_assert_eq(st4.box_tests, st1.box_tests, "packet %d: box tests", k);
                cr_assert_eq(st4.prim_tests, st1.prim_tests, "packet %d: primitive tests", k);
                cr_assert_eq(st4.csg_evals, st1.csg_evals, "packet %d: CSG evaluations", k);
            }
        }
        csg_world_free(w);
    }
    cr_assert_gt(hits, SCENES * BEAMS * PACKETS, "only %d hits", hits);
    cr_assert_gt(together, SCENES * BEAMS * PACKETS / 2);
    for (int i = 0; i < 4; i++)
        cr_assert(!s4[i]->failed);

    /* out of memory: fresh scratches that cannot grow */
    CsgNode *many[200];
    for (int i = 0; i < 200; i++) {
        double x = 4 * rnd(&seed) - 2, y = 4 * rnd(&seed) - 2, z = 4 * rnd(&seed) - 2;
        many[i] = translate(x, y, z, sphere(0.5));
    }
    set_root(node(CSG_UNION, 200, many));
    CsgWorld *w = world();
    scratch4_fini(NULL, more);  /* fresh ones, which must grow to hold anything */
    scratch4_init(NULL, more, s4);
    Beam b = {false, {0, 0, -40}, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, 0.01, 0.01};
    CsgRay r4[4];
    for (int i = 0; i < 4; i++)
        beam_ray(&b, -1 + 0.5 * i, 0, &r4[i]);
    CsgEnd h4[4], h1;
    bool g4[4];
    CsgStats st = {0};
    size_t limit = mem.limit;
    mem.limit = mem.used;
    csg_world_first_hit4(w, r4, 0, s4, &st, h4, g4);
    mem.limit = limit;
    int failed = 0;
    for (int i = 0; i < 4; i++) {
        bool g1 = csg_world_first_hit(w, &r4[i], 0, &s, &st, &h1);
        cr_assert(g1, "ray %d hits the cloud", i);
        if (s4[i]->failed) {
            cr_assert(!g4[i], "a failed ray answers a miss");
            failed++;
        } else {
            cr_assert(g4[i]);
            assert_same_end(&h4[i], &h1, 9, i);
        }
    }
    cr_assert_eq(failed, 3, "the three rays with fresh scratches ran out of memory");
    csg_world_free(w);
    scratch4_fini(&s, more);
}

/* A ray starting inside a top-level solid sees the surfaces of the solids it overlaps or
 * touches, as POV-Ray's union does (a reflected ray that enters a solid within the nearest
 * accepted hit, or an eye inside), where the merged solids hide them: a face two touching
 * boxes share, a ball's entry inside a bigger one.  For a root of a few solids, a BVH root,
 * one with an open tube kept apart, and four rays at once as for one; from outside, the
 * first hit is the merged one. */
Test(kernel, a_ray_from_inside_sees_each_top_level_solid)
{
    CsgScratch s, more[3], *s4[4];
    scratch4_init(&s, more, s4);
    for (int sc = 0; sc < 4; sc++) {
        /* boxes x in [i, i+1] touching in a row, then two spheres, the small one's entry at
         * x = 1.5 inside the big one; scene 1 has enough boxes for a BVH, scene 3 an open
         * tube far off (kept apart) */
        CsgNode *kids[12];
        int n = 0;
        int boxes = sc == 1 ? 9 : 2;
        for (int i = 0; i < boxes; i++)
            kids[n++] = translate(i, 0, 0, cube(1, 1, 1, false));
        kids[n++] = translate(0, 5, 0, sphere(2));
        kids[n++] = translate(2.5, 5, 0, sphere(1));
        if (sc == 3) {
            CsgNode *c = cylinder(1, 1, 1, false);
            c->u.cylinder.open = true;
            kids[n++] = translate(0, -20, 0, c);
        }
        set_root(node(CSG_UNION, (size_t)n, kids));
        CsgWorld *w = world();
        /* rays 0-3 start in the second box going -x (the walk meets the first box first),
         * 4-7 in the big sphere, 8-11 outside */
        CsgRay r[12];
        for (int i = 0; i < 12; i++) {
            double y = 0.2 + 0.2 * (i % 4);
            double o[3] = {i < 4 ? 1.5 : i < 8 ? 0 : -1, i < 4 || i >= 8 ? y : 5 + y - 0.5, 0.5};
            if (i >= 4 && i < 8)
                o[2] = 0;
            r[i] = (CsgRay){{o[0], o[1], o[2]}, {i < 4 ? -1 : 1, 0, 0}};
        }
        r[4].o[1] = 5;  /* along the spheres' line of centres */
        for (int g = 0; g < 12; g += 4) {
            CsgEnd h4[4], h1;
            bool g4[4];
            CsgStats st = {0};
            csg_world_first_hit4(w, &r[g], 0, s4, &st, h4, g4);
            for (int i = g; i < g + 4; i++) {
                bool g1 = csg_world_first_hit(w, &r[i], 0, &s, NULL, &h1);
                cr_assert(g1 && g4[i - g], "scene %d ray %d hits", sc, i);
                cr_assert_eq(h4[i - g].t, h1.t, "scene %d ray %d: four at once", sc, i);
                cr_assert_eq(h4[i - g].prim, h1.prim);
                double want;
                if (i < 4)
                    want = 0.5;  /* the face x = 1 the boxes share */
                else if (i < 8) {
                    double y = r[i].o[1] - 5;  /* the small sphere's entry */
                    want = 2.5 - sqrt(1 - y * y);
                } else
                    want = 1;  /* from outside: the first box's face x = 0 */
                cr_assert_float_eq(h1.t, want, 1e-12, "scene %d ray %d: t %.17g, want %.17g",
                                   sc, i, h1.t, want);
                if (i < 4) {
                    /* the boxes tie: the face is the second box's (normal -x), whose
                     * bounds the ray is in, as POV-Ray's bounding tree takes it first */
                    double p[3], nn[3];
                    for (int k = 0; k < 3; k++)
                        p[k] = r[i].o[k] + h1.t * r[i].d[k];
                    csg_end_normal(&h1, p, nn);
                    cr_assert_eq(nn[0], -1.0, "scene %d ray %d: the second box's face", sc, i);
                }
            }
        }
        csg_world_free(w);
    }
    scratch4_fini(&s, more);
}

/* Four shadow rays at once answer as csg_world_occluded does for each: neighbouring rays
 * from a beam's hits towards a point light, every subset of the four, with a fresh, a
 * carried, a stale and an out-of-range hint, and packets that go one by one (an axial ray,
 * another octant).  Out of memory, a ray's own scratch is marked failed. */
Test(kernel, four_shadow_rays_match_one_at_a_time)
{
    unsigned seed = 777;
    enum { N = 600, SCENES = 3, BEAMS = 30, PACKETS = 20 };
    CsgScratch s, more[3], *s4[4];
    scratch4_init(&s, more, s4);
    int blocked_n = 0, open_n = 0;
    for (int sc = 0; sc < SCENES; sc++) {
        set_mixed_union(&seed, sc, N);
        CsgWorld *w = world();
        uint32_t hint = 0;
        for (int bi = 0; bi < BEAMS; bi++) {
            Beam b;
            random_beam(&seed, false, 0.03, &b);
            /* above the cloud, or inside it with solids beyond it (outside the window) */
            double light[3] = {30 * rnd(&seed) - 15, 30 * rnd(&seed) - 15, 30};
            if (bi % 2)
                for (int a = 0; a < 3; a++)
                    light[a] = 16 * rnd(&seed) - 8;
            for (int k = 0; k < PACKETS; k++) {
                CsgRay cam[4], r4[4];
                beam_packet(&b, 2 * rnd(&seed) - 1, 2 * rnd(&seed) - 1, k, cam);
                double tmax[4];
                unsigned rays = 0;
                for (int i = 0; i < 4; i++) {  /* from each camera hit (or far along the
                                                  ray) towards the light */
                    CsgEnd e;
                    double t = csg_world_first_hit(w, &cam[i], 1e-6, &s, NULL, &e) ? e.t : 30;
                    double len = 0;
                    for (int a = 0; a < 3; a++) {
                        r4[i].o[a] = cam[i].o[a] + t * cam[i].d[a];
                        r4[i].d[a] = light[a] - r4[i].o[a];
                        len += r4[i].d[a] * r4[i].d[a];
                    }
                    len = sqrt(len);
                    for (int a = 0; a < 3; a++)
                        r4[i].d[a] /= len;
                    tmax[i] = len - 1e-6;
                    if (k % 3 == 1)  /* a window that ends among the solids */
                        tmax[i] = len * (0.1 + 0.5 * rnd(&seed));
                    if (k % 2 || rand_r(&seed) % 4)
                        rays |= 1u << i;
                }
                if (k % 5 == 4)
                    r4[0].d[k % 3] = 0;
                if (k % 11 == 3)
                    hint = (uint32_t)(rand_r(&seed) % (N + 5));  /* stale or out of range */
                if (k % 13 == 5)
                    hint = 0;
                bool b4[4];
                CsgStats st = {0};
                csg_world_occluded_hint4(w, r4, rays, 1e-6, tmax, s4, &st, &hint, b4);
                for (int i = 0; i < 4; i++) {
                    bool one = (rays >> i & 1) &&
                               csg_world_occluded(w, &r4[i], 1e-6, tmax[i], &s, NULL);
                    cr_assert_eq(b4[i], one, "scene %d beam %d packet %d ray %d", sc, bi, k, i);
                    if (rays >> i & 1) {
                        blocked_n += one;
                        open_n += !one;
                    }
                }
                cr_assert_eq(st.rays, (uint64_t)__builtin_popcount(rays));
            }
        }
        csg_world_free(w);
    }
    cr_assert_gt(blocked_n, SCENES * BEAMS * PACKETS / 2, "only %d blocked", blocked_n);
    cr_assert_gt(open_n, SCENES * BEAMS * PACKETS / 2, "only %d open", open_n);
    for (int i = 0; i < 4; i++)
        cr_assert(!s4[i]->failed);

    /* out of memory: rays through a cloud of CSG trees (which need scratch) with fresh
     * scratches that cannot grow */
    CsgNode *many[200];
    for (int i = 0; i < 200; i++) {
        double x = 4 * rnd(&seed) - 2, y = 4 * rnd(&seed) - 2, z = 4 * rnd(&seed) - 2;
        CsgNode *cut[10];  /* nine cutters: too many for stack lists, so scratch */
        cut[0] = sphere(0.6);
        for (int c = 1; c < 10; c++)
            cut[c] = translate(0.1 * c, 0, 0.7, sphere(0.05));
        many[i] = translate(x, y, z, node(CSG_DIFFERENCE, 10, cut));
    }
    set_root(node(CSG_UNION, 200, many));
    CsgWorld *w = world();
    scratch4_fini(NULL, more);  /* fresh ones, which must grow to hold anything */
    scratch4_init(NULL, more, s4);
    CsgRay r4[4];
    double tmax[4];
    for (int i = 0; i < 4; i++) {
        CsgRay r = {{-0.3 + 0.2 * i, 0.1, -40}, {0, 0, 1}};
        r4[i] = r;
        tmax[i] = 80;
    }
    bool b4[4];
    uint32_t hint = 0;
    CsgStats st = {0};
    size_t limit = mem.limit;
    mem.limit = mem.used;
    csg_world_occluded_hint4(w, r4, 0xf, 1e-6, tmax, s4, &st, &hint, b4);
    mem.limit = limit;
    int failed = 0;
    for (int i = 0; i < 4; i++) {
        if (s4[i]->failed) {
            cr_assert(!b4[i], "ray %d: out of memory answers open", i);
            failed++;
        } else {
            cr_assert_eq(b4[i], csg_world_occluded(w, &r4[i], 1e-6, tmax[i], &s, NULL));
        }
    }
    cr_assert(!s.failed, "the grown scratch's ray is answered");
    cr_assert_gt(failed, 0, "some ray ran out of memory");
    csg_world_free(w);
    scratch4_fini(&s, more);
}

/* A capped cylinder of radius r and height h centred at the origin, along axis ax. */
static CsgNode *axis_cylinder(double r, double h, int ax)
{
    CsgNode *c = cylinder(h, r, r, true);
    static const double m[3][3][4] = {{{0, 0, 1, 0}, {0, 1, 0, 0}, {-1, 0, 0, 0}},
                                      {{1, 0, 0, 0}, {0, 0, -1, 0}, {0, 1, 0, 0}},
                                      {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
    return xform(m[ax], c);
}

/* Four rays at once through a root of a few solids (no BVH: the flat path), first hits and
 * shadow rays: the CSG logo (a sphere less three axis cylinders) and random small trees of
 * spheres, boxes, cylinders, cones and ellipsoids, some standing on the axes (the four-lane
 * primitive tests), with rays from a camera near them, rays along an axis plane and into
 * another octant among them.  The same answers and first-hit counters as one at a time. */
Test(kernel, four_rays_through_a_root_of_a_few_solids)
{
    unsigned seed = 99;
    enum { SCENES = 60, BEAMS = 12, PACKETS = 12 };
    CsgScratch s, more[3], *s4[4];
    scratch4_init(&s, more, s4);
    int hits = 0, blocked_n = 0;
    for (int sc = 0; sc < SCENES; sc++) {
        if (sc % 4 == 0) {
            CsgNode *k[4] = {sphere(1), axis_cylinder(0.5, 3, 0), axis_cylinder(0.5, 3, 1),
                             axis_cylinder(0.5, 3, 2)};
            set_root(node(CSG_DIFFERENCE, 4, k));
        } else if (sc % 4 == 1) {
            /* blind holes in a cube: their floors are the cutters' caps, seen from outside */
            double d = 0.2 * (sc % 3);
            CsgNode *k[4] = {cube(2, 2, 2, true),
                             translate(1 - d, 0, 0, axis_cylinder(0.4, 1.2, 0)),
                             translate(0, -1 + d, 0, axis_cylinder(0.3, 1.2, 1)),
                             translate(0, 0, 1, axis_cylinder(0.5, 1.4 - d, 2))};
            set_root(node(CSG_DIFFERENCE, 4, k));
        } else {
            set_root(bounded_tree(&seed, 2));
        }
        CsgWorld *w = world();
        for (int bi = 0; bi < BEAMS; bi++) {
            Beam b = {bi % 4 == 3, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, 0.03, 0.03};
            double len = 0;
            for (int a = 0; a < 3; a++) {  /* from about 6 units away towards the middle */
                b.eye[a] = 12 * rnd(&seed) - 6;
                b.c[a] = rnd(&seed) - 0.5 - b.eye[a];
                len += b.c[a] * b.c[a];
            }
            len = sqrt(len);
            double t[3] = {0.3, 0.5, 0.8};
            for (int a = 0; a < 3; a++)
                b.c[a] /= len;
            cross3(b.c, t, b.u);
            len = sqrt(dot3(b.u, b.u));
            for (int a = 0; a < 3; a++)
                b.u[a] /= len;
            cross3(b.c, b.u, b.v);
            if (b.parallel)
                b.a = b.b = 0.4;
            double light[3] = {20 * rnd(&seed) - 10, 20 * rnd(&seed) - 10, 8};
            for (int k = 0; k < PACKETS; k++) {
                CsgRay r4[4];
                beam_packet(&b, 2 * rnd(&seed) - 1, 2 * rnd(&seed) - 1, k, r4);
                CsgStats st4 = {0}, st1 = {0};
                CsgEnd h4[4], h1;
                bool g4[4];
                csg_world_first_hit4(w, r4, 1e-6, s4, &st4, h4, g4);
                CsgRay sr[4];
                double tmax[4];
                for (int i = 0; i < 4; i++) {
                    bool g1 = csg_world_first_hit(w, &r4[i], 1e-6, &s, &st1, &h1);
                    cr_assert_eq(g4[i], g1, "scene %d beam %d packet %d ray %d", sc, bi, k, i);
                    if (g1) {
                        assert_same_end(&h4[i], &h1, sc, k);
                        hits++;
                    }
                    double tt = g1 ? h1.t : 8, l2 = 0;  /* a shadow ray from the hit */
                    for (int a = 0; a < 3; a++) {
                        sr[i].o[a] = r4[i].o[a] + tt * r4[i].d[a];
                        sr[i].d[a] = light[a] - sr[i].o[a];
                        l2 += sr[i].d[a] * sr[i].d[a];
                    }
                    for (int a = 0; a < 3; a++)
                        sr[i].d[a] /= sqrt(l2);
                    tmax[i] = sqrt(l2) - 1e-6;
                }
                cr_assert_eq(st4.box_tests, st1.box_tests, "packet %d: box tests", k);
                cr_assert_eq(st4.prim_tests, st1.prim_tests, "packet %d: primitive tests", k);
                cr_assert_eq(st4.csg_evals, st1.csg_evals, "packet %d: CSG evaluations", k);
                unsigned rays = k % 3 ? 0xfu : 0x5u;
                bool b4[4];
                uint32_t hint = 0;
                csg_world_occluded_hint4(w, sr, rays, 1e-6, tmax, s4, &st4, &hint, b4);
                for (int i = 0; i < 4; i++) {
                    bool one = (rays >> i & 1) &&
                               csg_world_occluded(w, &sr[i], 1e-6, tmax[i], &s, NULL);
                    cr_assert_eq(b4[i], one, "scene %d beam %d packet %d shadow %d", sc, bi, k,
                                 i);
                    blocked_n += one;
                }
            }
        }
        csg_world_free(w);
    }
    cr_assert_gt(hits, SCENES * BEAMS * PACKETS, "only %d hits", hits);
    cr_assert_gt(blocked_n, SCENES * BEAMS * PACKETS / 4, "only %d blocked", blocked_n);
    scratch4_fini(&s, more);
}

Test(kernel, reshot_ray_does_not_hit_the_same_surface)
{
    unsigned seed = 4242;
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    int checked = 0;
    for (int tree = 0; tree < 400; tree++) {
        set_root(random_tree(&seed, 3));
        CsgWorld *w = world();
        for (int k = 0; k < 40; k++) {
            CsgRay r;
            random_ray(&seed, &r);
            CsgEnd h;
            if (!csg_world_first_hit(w, &r, 0.0, &s, NULL, &h))
                continue;
            CsgEnd first = h;
            CsgRay r2 = r;
            for (int i = 0; i < 3; i++)
                r2.o[i] = r.o[i] + first.t * r.d[i];
            double eps = 1e-7;
            if (csg_world_first_hit(w, &r2, eps, &s, NULL, &h))
                cr_assert(!(h.prim == first.prim && h.surface == first.surface && h.t < 1e-6),
                          "re-hit the same surface at t=%g", h.t);
            checked++;
        }
        csg_world_free(w);
    }
    cr_assert_gt(checked, 500, "only %d rays hit", checked);
    csg_scratch_fini(&s);
}

Test(kernel, de_morgan_by_points)
{
    unsigned seed = 31337;
    for (int tree = 0; tree < 100; tree++) {
        CsgNode *a = random_tree(&seed, 2);
        CsgNode *b = random_tree(&seed, 2);
        CsgNode *lhs[2] = {op2(CSG_INTERSECTION, a, b), op2(CSG_UNION, a, b)};
        CsgNode *rhs[2] = {op2(CSG_DIFFERENCE, a, op2(CSG_DIFFERENCE, a, b)),
                           op2(CSG_UNION, op2(CSG_DIFFERENCE, a, b), b)};
        for (int j = 0; j < 2; j++) {
            set_root(lhs[j]);
            CsgWorld *wl = world();
            set_root(rhs[j]);
            CsgWorld *wr = world();
            for (int k = 0; k < 200; k++) {
                double p[3];
                for (int i = 0; i < 3; i++)
                    p[i] = 4 * rnd(&seed) - 2;
                cr_assert_eq(csg_world_inside(wl, p), csg_world_inside(wr, p));
            }
            csg_world_free(wl);
            csg_world_free(wr);
        }
    }
}

/* ---- volume ---------------------------------------------------------------------------- */

/* The closed form of each primitive against a Monte Carlo count of its inside test (the
 * intersection with a large cube forces the estimate): they agree within 4 standard errors. */
Test(kernel, volume_closed_forms_match_sampling)
{
    CsgNode *prims[6];
    prims[0] = sphere(1.5);
    prims[1] = cube(1, 2, 3, false);
    prims[2] = node(CSG_CYLINDER, 0, NULL);
    prims[2]->u.cylinder.h = 2;
    prims[2]->u.cylinder.r1 = 1;
    prims[2]->u.cylinder.r2 = 0.25;
    prims[3] = node(CSG_PARABOLOID, 0, NULL);
    prims[3]->u.paraboloid.r = 1;
    prims[3]->u.paraboloid.h = 2;
    prims[3]->u.paraboloid.bounded = true;
    for (int k = 4; k < 6; k++) {
        prims[k] = node(CSG_HYPERBOLOID, 0, NULL);
        prims[k]->u.hyperboloid.r = 0.7;
        prims[k]->u.hyperboloid.c = 0.5;
        prims[k]->u.hyperboloid.h = 3;
        prims[k]->u.hyperboloid.sheets = k - 3;
        prims[k]->u.hyperboloid.center = true;
        prims[k]->u.hyperboloid.bounded = true;
    }
    const double m[3][4] = {{2, 0.3, 0, 1}, {0, 1, 0, 0}, {0, 0, -0.5, 0}};
    for (int k = 0; k < 6; k++) {
        CsgNode *p = xform(m, prims[k]);
        set_root(p);
        CsgWorld *w = world();
        double err, exact = csg_world_volume(w, 0, 0, &err);
        cr_assert_eq(err, 0.0, "closed form for primitive %d", k);
        cr_assert_gt(exact, 0.0);
        csg_world_free(w);
        set_root(op2(CSG_INTERSECTION, p, cube(100, 100, 100, true)));
        w = world();
        double est = csg_world_volume(w, 400000, 7, &err);
        cr_assert_gt(err, 0.0);
        cr_assert(fabs(est - exact) < 4 * err, "primitive %d: exact %g, estimate %g +- %g", k,
                  exact, est, err);
        csg_world_free(w);
    }
}

/* A scratch that cannot grow: every query answers "nothing" and says so in s.failed, so a
 * caller can tell a miss from an error. */
Test(kernel, scratch_out_of_memory_is_reported)
{
    set_root(sphere(1));
    CsgWorld *w = world();
    CsgMem tight = {0};
    tight.limit = 1;  /* no interval list fits */
    CsgScratch s;
    csg_scratch_init(&s, &tight);
    CsgRay r = {{0, 0, -5}, {0, 0, 1}};
    CsgEnd e;
    CsgSpans sp;
    cr_assert_not(s.failed);
    cr_assert_eq(csg_world_spans(w, &r, &s, NULL, &sp), -1);
    cr_assert(s.failed);
    s.failed = false;
    cr_assert_not(csg_world_first_hit(w, &r, 0.0, &s, NULL, &e));
    cr_assert(s.failed, "a first hit that ran out of memory is not a plain miss");
    s.failed = false;
    cr_assert_not(csg_world_occluded(w, &r, 0.0, 10.0, &s, NULL));
    cr_assert(s.failed, "a shadow ray that ran out of memory is not a plain pass");
    csg_scratch_fini(&s);
    /* with room, the same queries hit and leave failed clear */
    csg_scratch_init(&s, &mem);
    cr_assert(csg_world_first_hit(w, &r, 0.0, &s, NULL, &e));
    cr_assert_float_eq(e.t, 4.0, 1e-12);
    cr_assert(csg_world_occluded(w, &r, 0.0, 10.0, &s, NULL));
    cr_assert_not(s.failed);
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* A difference with many cutters subtracts their union (which gets a BVH): the same
 * intervals, to the bit, as subtracting them one at a time. */
Test(kernel, many_cutters_match_one_at_a_time)
{
    unsigned seed = 4242;
    enum { CUTS = 20 };
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    for (int tree = 0; tree < 30; tree++) {
        CsgNode *kids[CUTS + 1];
        kids[0] = cube(3, 3, 3, true);
        for (int i = 1; i <= CUTS; i++)
            kids[i] = random_prim(&seed);
        set_root(node(CSG_DIFFERENCE, CUTS + 1, kids));
        CsgWorld *wf = world();
        CsgNode *chain = kids[0];
        for (int i = 1; i <= CUTS; i++)
            chain = op2(CSG_DIFFERENCE, chain, kids[i]);
        set_root(chain);
        CsgWorld *wc = world();
        for (int k = 0; k < 200; k++) {
            CsgRay r;
            random_ray(&seed, &r);
            CsgSpans a, b;
            cr_assert_eq(csg_world_spans(wf, &r, &s, NULL, &a), 0);
            size_t na = a.count;
            double ends[2 * (CUTS + 2)];
            cr_assert_leq(na, CUTS + 2);
            for (size_t i = 0; i < na; i++) {
                ends[2 * i] = a.items[i].in.t;
                ends[2 * i + 1] = a.items[i].out.t;
            }
            cr_assert_eq(csg_world_spans(wc, &r, &s, NULL, &b), 0);
            cr_assert_eq(b.count, na, "tree %d ray %d", tree, k);
            for (size_t i = 0; i < na; i++) {
                cr_assert_eq(b.items[i].in.t, ends[2 * i]);
                cr_assert_eq(b.items[i].out.t, ends[2 * i + 1]);
            }
        }
        csg_world_free(wf);
        csg_world_free(wc);
    }
    csg_scratch_fini(&s);
}

/* The shadow cache (csg_world_occluded_hint) never changes a shadow ray's answer: on a BVH
 * union of mixed kids (spheres, CSG trees, unbounded kids outside the tree), a small union
 * scanned in order and a lone solid, every ray is shot without a hint, with the hint a
 * renderer would keep (the last blocker, carried from ray to ray), and with a random one:
 * stale, out of range, or UINT32_MAX.  Rays come in runs from neighbouring points towards
 * one light, as a renderer's do, so the carried hint is often right, and a quarter are
 * parallel to an axis plane (the careful box test). */
Test(kernel, shadow_hint_does_not_change_the_answer)
{
    unsigned seed = 4242;
    enum { N = 200, SCENES = 3, RAYS = 3000 };
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    for (int sc = 0; sc < SCENES; sc++) {
        int nk = sc == 0 ? N : sc == 1 ? 5 : 1;
        CsgNode *kids[N];
        double sp = sc == 0 ? 16 : 3;  /* the small scenes packed closer */
        for (int i = 0; i < nk; i++) {
            double x = sp * (rnd(&seed) - 0.5), y = sp * (rnd(&seed) - 0.5);
            double z = sp * (rnd(&seed) - 0.5);
            CsgNode *k = rand_r(&seed) % 2 ? sphere(0.3 + 0.9 * rnd(&seed))
                                           : bounded_tree(&seed, 2);
            kids[i] = translate(x, y, z, k);
        }
        if (sc == 0) {
            kids[0] = half_space(0.1, 0, 1, -9);
            kids[1] = op2(CSG_DIFFERENCE, half_space(1, 0.2, 0, -9),
                          translate(-9, 0, 0, sphere(3)));
        }
        set_root(nk == 1 ? kids[0] : node(CSG_UNION, (size_t)nk, kids));
        CsgWorld *w = world();
        uint32_t run = 0;
        int blocked = 0;
        CsgStats with = {0}, without = {0};
        double light[3], o[3];
        for (int k = 0; k < RAYS; k++) {
            CsgRay r;
            if (k % 50 == 0) {  /* a new run: another light, another neighbourhood */
                for (int i = 0; i < 3; i++) {
                    light[i] = 1.5 * sp * (rnd(&seed) - 0.5);
                    o[i] = sp * (rnd(&seed) - 0.5);
                }
            }
            double tmin = 1e-3, tmax;
            if (k % 4 == 3) {
                random_ray(&seed, &r);
                for (int i = 0; i < 3; i++)
                    r.o[i] *= 5;
                tmin = rnd(&seed);
                tmax = tmin + 20 * rnd(&seed);
            } else {
                for (int i = 0; i < 3; i++) {
                    o[i] += 0.2 * rnd(&seed) - 0.1;
                    r.o[i] = o[i];
                    r.d[i] = light[i] - o[i];
                }
                tmax = 1 - 1e-3;
            }
            bool ref = csg_world_occluded(w, &r, tmin, tmax, &s, &without);
            uint32_t before = run;
            cr_assert_eq(csg_world_occluded_hint(w, &r, tmin, tmax, &s, &with, &run), ref,
                         "scene %d ray %d: carried hint %u", sc, k, before);
            if (ref && sc < 2) {
                cr_assert_geq(run, 1, "scene %d ray %d: a blocker is named", sc, k);
                uint32_t again = run;
                cr_assert(csg_world_occluded_hint(w, &r, tmin, tmax, &s, NULL, &again));
                cr_assert_eq(again, run, "scene %d ray %d: the named blocker blocks", sc, k);
            } else if (!ref) {
                cr_assert_eq(run, before, "scene %d ray %d: a miss keeps the hint", sc, k);
            }
            uint32_t stale = k % 7 == 0 ? UINT32_MAX : (uint32_t)rand_r(&seed) % (3 * N);
            cr_assert_eq(csg_world_occluded_hint(w, &r, tmin, tmax, &s, NULL, &stale), ref,
                         "scene %d ray %d: stale hint", sc, k);
            if (k % 10 == 0)  /* every hint, so each kid is once the one passed over */
                for (uint32_t h = 0; h < 2 * N + 2; h++) {
                    uint32_t any = h;
                    cr_assert_eq(csg_world_occluded_hint(w, &r, tmin, tmax, &s, NULL, &any),
                                 ref, "scene %d ray %d: hint %u", sc, k, h);
                }
            blocked += ref;
        }
        cr_assert_not(s.failed);
        cr_assert_gt(blocked, RAYS / 10, "scene %d: only %d rays blocked", sc, blocked);
        if (sc == 0)
            cr_assert_lt(with.box_tests + with.prim_tests,
                         without.box_tests + without.prim_tests,
                         "the carried hint saves tests");
        csg_world_free(w);
    }
    csg_scratch_fini(&s);
}

/* csg_world_cone_misses is a promise about every ray of a cone: where it says they all
 * miss, rays through the cone's corners, its edges and inside (as a camera tile's pixels)
 * each miss, and their counters are exactly those it added.  Scenes: a root of a few solids
 * (the logo) and a top-level BVH of spheres; cones of every size from eyes inside, beside
 * and far from the solids, some wholly behind the eye.  Both answers must occur. */
Test(kernel, cone_misses_only_where_every_ray_misses)
{
    unsigned seed = 4242;
    enum { SCENES = 4, CONES = 400, RAYS = 40 };
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    int said = 0, unsure = 0;
    for (int sc = 0; sc < SCENES; sc++) {
        if (sc % 2 == 0) {
            CsgNode *k[4] = {sphere(1), axis_cylinder(0.5, 3, 0), axis_cylinder(0.5, 3, 1),
                             axis_cylinder(0.5, 3, 2)};
            set_root(node(CSG_DIFFERENCE, 4, k));
        } else {
            enum { N = 60 };
            CsgNode *kids[N];
            for (int i = 0; i < N; i++)
                kids[i] = translate(6 * rnd(&seed) - 3, 6 * rnd(&seed) - 3, 6 * rnd(&seed) - 3,
                                    sphere(0.1 + 0.3 * rnd(&seed)));
            set_root(node(CSG_UNION, N, kids));
        }
        CsgWorld *w = world();
        for (int c = 0; c < CONES; c++) {
            double eye[3], fwd[3], u[3], v[3], q[4][3];
            double far = c % 3 == 0 ? 4 : c % 3 == 1 ? 12 : 60;
            for (int a = 0; a < 3; a++) {
                eye[a] = far * (2 * rnd(&seed) - 1);
                fwd[a] = 2 * rnd(&seed) - 1;
                u[a] = 2 * rnd(&seed) - 1;
                v[a] = 2 * rnd(&seed) - 1;
            }
            double size = c % 4 == 0 ? 1.0 : c % 4 == 1 ? 0.1 : c % 4 == 2 ? 0.01 : 0.001;
            for (int a = 0; a < 3; a++) {  /* a parallelogram about fwd, in order around it */
                q[0][a] = fwd[a] - size * u[a] - size * v[a];
                q[1][a] = fwd[a] + size * u[a] - size * v[a];
                q[2][a] = fwd[a] + size * u[a] + size * v[a];
                q[3][a] = fwd[a] - size * u[a] + size * v[a];
            }
            const double *const qs[4] = {q[0], q[1], q[2], q[3]};
            CsgStats claimed = {0};
            if (!csg_world_cone_misses(w, eye, qs, RAYS, &claimed)) {
                cr_assert_eq(claimed.rays + claimed.box_tests, 0, "nothing counted");
                unsure++;
                continue;
            }
            said++;
            CsgStats st = {0};
            for (int k = 0; k < RAYS; k++) {
                /* the corners, the edges' middles, then points inside */
                double x = k < 4 ? (k == 1 || k == 2) : k < 8 ? 0.5 : rnd(&seed);
                double y = k < 4 ? k >= 2 : k < 8 ? (k % 2) : rnd(&seed);
                CsgRay r;
                memcpy(r.o, eye, sizeof r.o);
                double len = 0;
                for (int a = 0; a < 3; a++) {
                    r.d[a] = (1 - y) * ((1 - x) * q[0][a] + x * q[1][a]) +
                             y * ((1 - x) * q[3][a] + x * q[2][a]);
                    len += r.d[a] * r.d[a];
                }
                for (int a = 0; a < 3; a++)
                    r.d[a] /= sqrt(len);
                CsgEnd e;
                cr_assert_not(csg_world_first_hit(w, &r, 1e-6, &s, &st, &e),
                              "scene %d cone %d ray %d: promised a miss, hit at %g", sc, c, k,
                              e.t);
            }
            cr_assert_eq(st.rays, claimed.rays, "scene %d cone %d: rays", sc, c);
            cr_assert_eq(st.box_tests, claimed.box_tests, "scene %d cone %d: box tests", sc, c);
            cr_assert_eq(st.prim_tests, claimed.prim_tests, "scene %d cone %d", sc, c);
            cr_assert_eq(st.csg_evals, claimed.csg_evals, "scene %d cone %d", sc, c);
        }
        csg_world_free(w);
    }
    cr_assert_gt(said, SCENES * CONES / 10, "only %d cones said to miss", said);
    cr_assert_gt(unsure, SCENES * CONES / 10, "only %d cones left to the rays", unsure);
    cr_assert_not(s.failed);
    csg_scratch_fini(&s);
}
