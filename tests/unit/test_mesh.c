/* test_mesh.c - meshes and polygons in the kernel: analytic triangle and polygon hits, the
 * watertight rule on shared edges and vertices, a leak count over millions of rays, the
 * topology check, mesh-quadric booleans, inside against the intervals, the triangle BVH
 * against brute force, smooth normals, and surfaces in the world. */
#include <criterion/criterion.h>

#include "csg.h"
#include "mesh.h"
#include "scene_fixture.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

TestSuite(mesh, .init = scene_setup, .fini = scene_teardown);

/* ---- building scenes ---------------------------------------------------------------------- */

/* A mesh under construction: triangles counter-clockwise seen from outside. */
typedef struct Gen {
    double *pts;
    size_t np, capp;
    uint32_t *tri;
    size_t nt, capt;
} Gen;

static uint32_t gen_point(Gen *g, double x, double y, double z)
{
    if (g->np == g->capp) {
        g->capp = g->capp ? 2 * g->capp : 256;
        g->pts = realloc(g->pts, 3 * g->capp * sizeof *g->pts);
    }
    g->pts[3 * g->np] = x;
    g->pts[3 * g->np + 1] = y;
    g->pts[3 * g->np + 2] = z;
    return (uint32_t)g->np++;
}

static void gen_tri(Gen *g, uint32_t a, uint32_t b, uint32_t c)
{
    if (g->nt == g->capt) {
        g->capt = g->capt ? 2 * g->capt : 256;
        g->tri = realloc(g->tri, 3 * g->capt * sizeof *g->tri);
    }
    g->tri[3 * g->nt] = a;
    g->tri[3 * g->nt + 1] = b;
    g->tri[3 * g->nt + 2] = c;
    g->nt++;
}

static void gen_free(Gen *g)
{
    free(g->pts);
    free(g->tri);
}

/* A polyhedron node of g, faces written clockwise from outside as OpenSCAD wants them. */
static CsgNode *gen_node(const Gen *g)
{
    CsgNode *n = csg_node_new(scene, CSG_POLYHEDRON);
    double *p = csg_arena_alloc(&scene->arena, 3 * g->np * sizeof *p);
    uint32_t *idx = csg_arena_alloc(&scene->arena, 3 * g->nt * sizeof *idx);
    uint32_t *st = csg_arena_alloc(&scene->arena, (g->nt + 1) * sizeof *st);
    memcpy(p, g->pts, 3 * g->np * sizeof *p);
    for (size_t t = 0; t < g->nt; t++) {
        idx[3 * t] = g->tri[3 * t];
        idx[3 * t + 1] = g->tri[3 * t + 2];
        idx[3 * t + 2] = g->tri[3 * t + 1];
        st[t] = (uint32_t)(3 * t);
    }
    st[g->nt] = (uint32_t)(3 * g->nt);
    n->u.poly.points = p;
    n->u.poly.npoints = g->np;
    n->u.poly.indices = idx;
    n->u.poly.face_start = st;
    n->u.poly.nfaces = g->nt;
    n->u.poly.convexity = 1;
    return n;
}

/* A polyhedron node from literal OpenSCAD-style faces (each ended by -1). */
static CsgNode *poly_node(const double *pts, size_t np, const int *faces, size_t nidx)
{
    CsgNode *n = csg_node_new(scene, CSG_POLYHEDRON);
    double *p = csg_arena_alloc(&scene->arena, 3 * np * sizeof *p);
    uint32_t *idx = csg_arena_alloc(&scene->arena, nidx * sizeof *idx);
    uint32_t *st = csg_arena_alloc(&scene->arena, (nidx + 1) * sizeof *st);
    memcpy(p, pts, 3 * np * sizeof *p);
    size_t k = 0, nf = 0;
    st[0] = 0;
    for (size_t i = 0; i < nidx; i++) {
        if (faces[i] < 0) {
            st[++nf] = (uint32_t)k;
            continue;
        }
        idx[k++] = (uint32_t)faces[i];
    }
    n->u.poly.points = p;
    n->u.poly.npoints = np;
    n->u.poly.indices = idx;
    n->u.poly.face_start = st;
    n->u.poly.nfaces = nf;
    n->u.poly.convexity = 1;
    return n;
}

/* The unit cube [0, 1]^3 as OpenSCAD's documentation writes it: quads, clockwise. */
static const double cube_pts[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,
                                  0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
static const int cube_faces[] = {0, 1, 2, 3, -1, 4, 5, 1, 0, -1, 7, 6, 5, 4, -1,
                                 5, 6, 2, 1, -1, 6, 7, 3, 2, -1, 7, 4, 0, 3, -1};

static CsgNode *cube_mesh(void)
{
    return poly_node(cube_pts, 8, cube_faces, sizeof cube_faces / sizeof *cube_faces);
}

/* The box [0, n]^3 with every face cut into unit squares of two triangles: its corners are
 * on the integer lattice, so axis-aligned rays from lattice points cross edges and
 * vertices exactly. */
static void gen_grid_box(Gen *g, int n)
{
    for (int axis = 0; axis < 3; axis++)
        for (int side = 0; side < 2; side++) {
            int u = (axis + 1) % 3, v = (axis + 2) % 3;
            uint32_t base = (uint32_t)g->np;
            for (int i = 0; i <= n; i++)
                for (int j = 0; j <= n; j++) {
                    double p[3];
                    p[axis] = side ? n : 0;
                    p[u] = i;
                    p[v] = j;
                    gen_point(g, p[0], p[1], p[2]);
                }
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++) {
                    uint32_t a = base + (uint32_t)(i * (n + 1) + j), b = a + (uint32_t)(n + 1),
                             c = b + 1, d = a + 1;
                    bool flip = (i + j) % 2;  /* both diagonals, to vary the fans */
                    if (side) {               /* (u, v, axis) is right-handed: +axis is out */
                        if (flip) { gen_tri(g, a, b, c); gen_tri(g, a, c, d); }
                        else { gen_tri(g, a, b, d); gen_tri(g, b, c, d); }
                    } else {
                        if (flip) { gen_tri(g, a, c, b); gen_tri(g, a, d, c); }
                        else { gen_tri(g, a, d, b); gen_tri(g, b, d, c); }
                    }
                }
        }
}

/* Points of the grid box are repeated along its edges; merge them exactly. */
static void gen_weld(Gen *g)
{
    uint32_t *map = malloc(g->np * sizeof *map);
    size_t m = 0;
    for (size_t i = 0; i < g->np; i++) {
        size_t j = 0;
        for (; j < m; j++)
            if (!memcmp(g->pts + 3 * j, g->pts + 3 * i, 3 * sizeof *g->pts))
                break;
        if (j == m) {
            memmove(g->pts + 3 * m, g->pts + 3 * i, 3 * sizeof *g->pts);
            m++;
        }
        map[i] = (uint32_t)j;
    }
    for (size_t t = 0; t < 3 * g->nt; t++)
        g->tri[t] = map[g->tri[t]];
    g->np = m;
    free(map);
}

/* A UV sphere of radius r: nu segments around, nv from pole to pole. */
static void gen_sphere(Gen *g, double r, int nu, int nv)
{
    uint32_t south = gen_point(g, 0, 0, -r), north = gen_point(g, 0, 0, r);
    uint32_t base = (uint32_t)g->np;
    for (int j = 1; j < nv; j++) {
        double th = M_PI * j / nv - M_PI / 2;
        for (int i = 0; i < nu; i++) {
            double ph = 2 * M_PI * i / nu;
            gen_point(g, r * cos(th) * cos(ph), r * cos(th) * sin(ph), r * sin(th));
        }
    }
#define RING(j, i) (base + (uint32_t)(((j) - 1) * nu + ((i) % nu)))
    for (int i = 0; i < nu; i++) {
        gen_tri(g, south, RING(1, i + 1), RING(1, i));
        gen_tri(g, north, RING(nv - 1, i), RING(nv - 1, i + 1));
        for (int j = 1; j < nv - 1; j++) {
            gen_tri(g, RING(j, i), RING(j, i + 1), RING(j + 1, i + 1));
            gen_tri(g, RING(j, i), RING(j + 1, i + 1), RING(j + 1, i));
        }
    }
#undef RING
}

/* A torus around z: tube radius b at distance a; not convex, with a hole. */
static void gen_torus(Gen *g, double a, double b, int nu, int nv)
{
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++) {
            double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
            gen_point(g, (a + b * cos(v)) * cos(u), (a + b * cos(v)) * sin(u), b * sin(v));
        }
    for (int i = 0; i < nu; i++)
        for (int j = 0; j < nv; j++) {
            uint32_t p = (uint32_t)(i * nv + j), q = (uint32_t)(((i + 1) % nu) * nv + j);
            uint32_t p1 = (uint32_t)(i * nv + (j + 1) % nv);
            uint32_t q1 = (uint32_t)(((i + 1) % nu) * nv + (j + 1) % nv);
            gen_tri(g, p, q, q1);
            gen_tri(g, p, q1, p1);
        }
}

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

static CsgNode *op2(CsgKind k, CsgNode *a, CsgNode *b)
{
    CsgNode *kids[2] = {a, b};
    return node(k, 2, kids);
}

static CsgNode *sphere(double r)
{
    CsgNode *n = node(CSG_SPHERE, 0, NULL);
    n->u.sphere.r = r;
    return n;
}

static CsgNode *cube(double s)
{
    CsgNode *n = node(CSG_CUBE, 0, NULL);
    n->u.cube.size[0] = n->u.cube.size[1] = n->u.cube.size[2] = s;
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

static void set_roots(CsgNode **roots, size_t n)
{
    scene->roots = csg_arena_alloc(&scene->arena, n * sizeof *roots);
    memcpy(scene->roots, roots, n * sizeof *roots);
    scene->count = n;
}

static CsgWorld *world_of(CsgNode *root)
{
    set_roots(&root, 1);
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    cr_assert(w);
    cr_assert_null(err, "build error: %s", err ? err : "");
    return w;
}

static CsgSpans shoot(const CsgWorld *w, CsgScratch *s, const double o[3], const double d[3])
{
    CsgRay r;
    memcpy(r.o, o, sizeof r.o);
    memcpy(r.d, d, sizeof r.d);
    CsgSpans sp;
    cr_assert_eq(csg_world_spans(w, &r, s, NULL, &sp), 0);
    return sp;
}

static double rnd(uint64_t *s)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return (double)((*s * 2685821657736338717ull) >> 11) * 0x1p-53;
}

static void rnd_dir(uint64_t *s, double d[3])
{
    double l;
    do {
        for (int i = 0; i < 3; i++)
            d[i] = 2 * rnd(s) - 1;
        l = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    } while (l > 1 || l < 1e-3);
    l = sqrt(l);
    for (int i = 0; i < 3; i++)
        d[i] /= l;
}

/* ---- ray-triangle ------------------------------------------------------------------------- */

static MeshTri tri(double ax, double ay, double az, double bx, double by, double bz, double cx,
                   double cy, double cz)
{
    MeshTri t = {{{ax, ay, az}, {bx, by, bz}, {cx, cy, cz}}};
    return t;
}

static int hit1(const MeshTri *t, double ox, double oy, double oz, double dx, double dy,
                double dz, double *th, double b[3])
{
    CsgRay r = {{ox, oy, oz}, {dx, dy, dz}};
    TriRay q;
    tri_ray_init(&q, &r);
    return tri_hit(&q, t, th, b);
}

Test(mesh, triangle_analytic_hit)
{
    MeshTri t = tri(0, 0, 0, 2, 0, 0, 0, 2, 0);  /* normal +z */
    double th, b[3];
    cr_assert_eq(hit1(&t, 0.5, 0.25, 3, 0, 0, -1, &th, b), 1, "down onto +z face: entering");
    cr_assert_float_eq(th, 3.0, 1e-15);
    cr_assert_float_eq(b[0], 0.625, 1e-15);
    cr_assert_float_eq(b[1], 0.25, 1e-15);
    cr_assert_float_eq(b[2], 0.125, 1e-15);
    cr_assert_eq(hit1(&t, 0.5, 0.25, -1, 0, 0, 2, &th, NULL), -1, "up through it: leaving");
    cr_assert_float_eq(th, 0.5, 1e-15);
    cr_assert_eq(hit1(&t, 1.5, 1.5, 3, 0, 0, -1, &th, NULL), 0, "beyond the hypotenuse");
    cr_assert_eq(hit1(&t, -0.1, 0.5, 3, 0, 0, -1, &th, NULL), 0, "left of it");
    cr_assert_eq(hit1(&t, -1, 0.5, 0, 1, 0, 0, &th, NULL), 0, "in its plane: edge-on");
    cr_assert_eq(hit1(&t, 0.5, 0.5, 1, 0, 0, 0, &th, NULL), 0, "no direction");
    /* an oblique ray: t where it meets z = 0 */
    cr_assert_eq(hit1(&t, -0.5, -0.75, 2, 1, 1, -2, &th, NULL), 1);
    cr_assert_float_eq(th, 1.0, 1e-15);
}

/* A ray exactly on a shared edge or vertex is counted by exactly one of the triangles. */
static int count_hits(const MeshTri *ts, int n, double ox, double oy, double oz, double dx,
                      double dy, double dz)
{
    int c = 0;
    for (int i = 0; i < n; i++) {
        double th;
        c += hit1(&ts[i], ox, oy, oz, dx, dy, dz, &th, NULL) != 0;
    }
    return c;
}

Test(mesh, shared_edge_counts_once)
{
    MeshTri q[2] = {tri(0, 0, 0, 1, 0, 0, 1, 1, 0), tri(0, 0, 0, 1, 1, 0, 0, 1, 0)};
    for (int k = 1; k < 64; k++) {  /* points along the diagonal inside the square */
        double s = k / 64.0;
        cr_assert_eq(count_hits(q, 2, s, s, 1, 0, 0, -1), 1, "down through (%g, %g)", s, s);
        cr_assert_eq(count_hits(q, 2, s, s, -1, 0, 0, 1), 1, "up through (%g, %g)", s, s);
        cr_assert_eq(count_hits(q, 2, s - 1, s - 1, 1, 1, 1, -1), 1, "obliquely at (%g, %g)",
                     s, s);
    }
}

Test(mesh, fan_vertex_counts_once)
{
    /* six triangles around (0.3, 0.2, 0), counter-clockwise from +z */
    MeshTri f[6];
    double c[2] = {0.3, 0.2}, rim[6][2];
    for (int i = 0; i < 6; i++) {
        rim[i][0] = c[0] + cos(2 * M_PI * i / 6);
        rim[i][1] = c[1] + sin(2 * M_PI * i / 6);
    }
    for (int i = 0; i < 6; i++)
        f[i] = tri(c[0], c[1], 0, rim[i][0], rim[i][1], 0, rim[(i + 1) % 6][0],
                   rim[(i + 1) % 6][1], 0);
    const double dirs[][3] = {{0, 0, -1}, {0, 0, 1}, {0.3, -0.2, -1}, {-1, 2, 5}, {1e-9, 0, -1}};
    for (size_t k = 0; k < sizeof dirs / sizeof *dirs; k++) {
        const double *d = dirs[k];
        cr_assert_eq(count_hits(f, 6, c[0] - d[0], c[1] - d[1], -d[2], d[0], d[1], d[2]), 1,
                     "direction %zu through the shared vertex", k);
    }
}

/* A tent's two roof faces share the ridge.  A ray straight down onto the ridge crosses the
 * roof: counted once.  A level ray along the ridge's height, seen from the side, only
 * grazes it: counted twice or not at all, never once, so in and out stay paired. */
Test(mesh, ridge_counts_once_across_and_evenly_grazing)
{
    MeshTri ridge[2] = {tri(0, 0, 0, 1, 0, 1, 1, 1, 1), tri(1, 0, 1, 2, 0, 0, 1, 1, 1)};
    for (int k = 1; k < 32; k++) {
        double y = k / 32.0;
        cr_assert_eq(count_hits(ridge, 2, 1, y, 3, 0, 0, -1), 1, "across the ridge at %g", y);
        int c = count_hits(ridge, 2, -3, y, 1, 1, 0, 0);
        cr_assert(c == 0 || c == 2, "grazing the ridge at y = %g counted %d times", y, c);
    }
}

/* ---- the leak test ------------------------------------------------------------------------ */

/* Every line through the inside of a convex closed mesh must give exactly one interval
 * around that inside point; a leak (a ray slipping between two triangles) or a double count
 * on an edge would give none, two, or an interval that misses the point. */
static int leaks_along(const CsgWorld *w, CsgScratch *s, const double p[3], const double d[3])
{
    double o[3] = {p[0] - 5 * d[0], p[1] - 5 * d[1], p[2] - 5 * d[2]};
    CsgSpans sp = shoot(w, s, o, d);
    return !(sp.count == 1 && sp.items[0].in.t < 5 && sp.items[0].out.t > 5);
}

Test(mesh, closed_mesh_does_not_leak, .timeout = 300)
{
    Gen g = {0};
    gen_sphere(&g, 1.0, 96, 48);
    CsgWorld *w = world_of(gen_node(&g));
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    uint64_t seed = 0x1234567;
    long leaks = 0, rays = 0;
    /* rays through random inside points (within the mesh's inscribed radius) aimed at the
     * mesh's vertices, which puts them on or next to vertices and edges */
    for (long k = 0; k < 1000000; k++) {
        double p[3], d[3];
        rnd_dir(&seed, p);
        double rr = 0.9 * cbrt(rnd(&seed));
        for (int i = 0; i < 3; i++)
            p[i] *= rr;
        const double *v = g.pts + 3 * (size_t)(k % (long)g.np);
        for (int i = 0; i < 3; i++)
            d[i] = v[i] - p[i];
        if (k & 1)
            rnd_dir(&seed, d);  /* and random directions */
        leaks += leaks_along(w, &s, p, d);
        rays++;
    }
    csg_world_free(w);
    gen_free(&g);
    /* the grid box: lattice rays along the axes and the face diagonals, which run exactly
     * along triangle edges and through vertices */
    Gen b = {0};
    gen_grid_box(&b, 8);
    gen_weld(&b);
    w = world_of(gen_node(&b));
    const double dirs[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, 0, -1},
                              {1, 1, 0}, {0, 1, 1}, {1, 0, 1}, {1, -1, 0}, {1, 1, 1}};
    for (int rep = 0; rep < 10; rep++)
        for (size_t k = 0; k < sizeof dirs / sizeof *dirs; k++)
            for (int i = 1; i < 64; i++)
                for (int j = 1; j < 64; j++) {
                    /* through inside lattice points (i/8, j/8 steps on the grid), all axes */
                    double p[3] = {i / 8.0, j / 8.0, (double)(1 + (i * j + rep) % 7)};
                    double pp[3] = {p[(rep) % 3], p[(rep + 1) % 3], p[(rep + 2) % 3]};
                    leaks += leaks_along(w, &s, pp, dirs[k]);
                    rays++;
                }
    csg_world_free(w);
    gen_free(&b);
    csg_scratch_fini(&s);
    cr_assert_geq(rays, 1000000);
    cr_assert_eq(leaks, 0, "%ld of %ld rays leaked", leaks, rays);
}

/* ---- ray-polygon -------------------------------------------------------------------------- */

static Mesh *polygon_mesh(CsgWorld **wout, const double *pts, size_t np, const int *paths,
                          size_t nidx, int rule)
{
    CsgNode *n = poly_node(pts, np, paths, nidx);
    n->u.poly.polygon = true;
    n->u.poly.rule = (uint8_t)rule;
    *wout = world_of(n);
    const CsgWorld *w = *wout;
    cr_assert(w->surfaces, "a polygon is a surface");
    return (Mesh *)w->surfaces->prim->mesh;
}

Test(mesh, polygon_rules_pentagram)
{
    double pts[15];
    for (int i = 0; i < 5; i++) {  /* a pentagram: every second corner of a pentagon */
        double a = M_PI / 2 + 2 * M_PI * (2 * i % 5) / 5;
        pts[3 * i] = cos(a);
        pts[3 * i + 1] = sin(a);
        pts[3 * i + 2] = 2;
    }
    const int path[] = {0, 1, 2, 3, 4, -1};
    CsgWorld *w;
    Mesh *eo = polygon_mesh(&w, pts, 5, path, 6, CSG_RULE_EVENODD);
    cr_assert_not(polygon_contains(eo, 0, 0), "even-odd: the centre is a hole");
    cr_assert(polygon_contains(eo, 0, 0.6), "even-odd: a point of the star");
    cr_assert_not(polygon_contains(eo, 0, 1.1), "outside");
    csg_world_free(w);
    Mesh *nz = polygon_mesh(&w, pts, 5, path, 6, CSG_RULE_NONZERO);
    cr_assert(polygon_contains(nz, 0, 0), "non-zero: the centre winds twice");
    cr_assert(polygon_contains(nz, 0, 0.6));
    cr_assert_not(polygon_contains(nz, 0, 1.1));
    double t;
    CsgRay down = {{0, 0, 5}, {0, 0, -1}}, up = {{0, 0, 5}, {0, 0, 1}},
           flat = {{0, 0, 2}, {1, 0, 0}};
    cr_assert(polygon_hit(nz, &down, 0, CSG_INF, &t));
    cr_assert_float_eq(t, 3.0, 1e-12);
    cr_assert_not(polygon_hit(nz, &up, 0, CSG_INF, &t), "the plane is behind the origin");
    cr_assert_not(polygon_hit(nz, &flat, 0, CSG_INF, &t), "parallel to the plane");
    csg_world_free(w);
}

Test(mesh, polygon_concave_collinear_repeated_and_holes)
{
    /* a C shape in the plane x = 1 (so the projection drops x), with a collinear corner
     * (index 1) and a repeated one (index 3 twice), then a square hole in its top arm */
    const double pts[] = {1, 0, 0, 1, 1.5, 0, 1, 3, 0, 1, 3, 1, 1, 1, 1, 1, 1, 2, 1, 3, 2,
                          1, 3, 3, 1, 0, 3,
                          1, 0.2, 2.2, 1, 0.8, 2.2, 1, 0.8, 2.8, 1, 0.2, 2.8};
    const int paths[] = {0, 1, 2, 3, 3, 4, 5, 6, 7, 8, -1, 9, 10, 11, 12, -1};
    CsgWorld *w;
    Mesh *m = polygon_mesh(&w, pts, 13, paths, 16, CSG_RULE_EVENODD);
    cr_assert_eq(m->ax, 1);  /* u = y, v = z */
    cr_assert(polygon_contains(m, 0.5, 0.5), "bottom arm");
    cr_assert(polygon_contains(m, 2.5, 0.5), "bottom arm, past the collinear corner");
    cr_assert(polygon_contains(m, 0.5, 1.5), "the spine");
    cr_assert_not(polygon_contains(m, 2, 1.5), "the notch of the C");
    cr_assert_not(polygon_contains(m, 0.5, 2.5), "the hole");
    cr_assert(polygon_contains(m, 0.1, 2.5), "beside the hole");
    cr_assert_not(polygon_contains(m, 3.5, 0.5), "outside");
    csg_world_free(w);
}

/* ---- topology ----------------------------------------------------------------------------- */

Test(mesh, topology_names_the_first_bad_edge)
{
    uint32_t e[2];
    cr_assert_eq(csg_mesh_check(cube_mesh(), &mem, e), CSG_TOPO_CLOSED);
    const int open[] = {0, 1, 2, 3, -1, 4, 5, 1, 0, -1, 7, 6, 5, 4, -1, 5, 6, 2, 1, -1,
                        6, 7, 3, 2, -1};
    cr_assert_eq(csg_mesh_check(poly_node(cube_pts, 8, open, 25), &mem, e), CSG_TOPO_OPEN);
    cr_assert(e[0] == 3 && e[1] == 0, "first bad edge %u -> %u", e[0], e[1]);
    const int flipped[] = {3, 2, 1, 0, -1, 4, 5, 1, 0, -1, 7, 6, 5, 4, -1, 5, 6, 2, 1, -1,
                           6, 7, 3, 2, -1, 7, 4, 0, 3, -1};
    cr_assert_eq(csg_mesh_check(poly_node(cube_pts, 8, flipped, 30), &mem, e),
                 CSG_TOPO_MISWOUND);
    cr_assert(e[0] == 3 && e[1] == 2, "first bad edge %u -> %u", e[0], e[1]);
    int twice[40];
    memcpy(twice, cube_faces, sizeof cube_faces);
    const int extra[] = {0, 1, 2, 3, -1};
    memcpy(twice + 30, extra, sizeof extra);
    cr_assert_eq(csg_mesh_check(poly_node(cube_pts, 8, twice, 35), &mem, e),
                 CSG_TOPO_NONMANIFOLD);
    const int none[] = {0, 1, 1, -1, 2, -1};
    cr_assert_eq(csg_mesh_check(poly_node(cube_pts, 8, none, 6), &mem, e), CSG_TOPO_EMPTY);
    /* repeated points inside a face, and a closing repeat, are not edges */
    const int rep[] = {0, 1, 1, 2, 3, 0, -1, 4, 5, 1, 0, -1, 7, 6, 5, 4, -1, 5, 6, 2, 1, -1,
                       6, 7, 3, 2, -1, 7, 4, 0, 3, -1};
    cr_assert_eq(csg_mesh_check(poly_node(cube_pts, 8, rep, 32), &mem, e), CSG_TOPO_CLOSED);
}

/* ---- mesh against quadrics ---------------------------------------------------------------- */

static void assert_same_spans(CsgSpans a, CsgSpans b, const char *what)
{
    cr_assert_eq(a.count, b.count, "%s: %zu intervals against %zu", what, a.count, b.count);
    for (size_t i = 0; i < a.count; i++) {
        /* the mesh's t comes from a different formula than the box's slabs */
        cr_assert_float_eq(a.items[i].in.t, b.items[i].in.t, 1e-12, "%s: in %zu", what, i);
        cr_assert_float_eq(a.items[i].out.t, b.items[i].out.t, 1e-12, "%s: out %zu", what, i);
        cr_assert_eq(a.items[i].in.flip, b.items[i].in.flip, "%s: flip %zu", what, i);
    }
}

Test(mesh, mesh_quadric_booleans_match_the_box)
{
    const CsgKind ops[] = {CSG_UNION, CSG_INTERSECTION, CSG_DIFFERENCE};
    const double sc[3][4] = {{3, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 3, 0}};
    CsgScratch s1, s2;
    csg_scratch_init(&s1, &mem);
    csg_scratch_init(&s2, &mem);
    uint64_t seed = 99;
    for (size_t k = 0; k < 3; k++) {
        CsgNode *m = op2(ops[k], xform(sc, cube_mesh()), sphere(2));
        CsgNode *q = op2(ops[k], cube(3), sphere(2));
        CsgWorld *wm = world_of(m);
        CsgWorld *wq = world_of(q);
        for (int i = 0; i < 2000; i++) {
            double o[3], d[3];
            rnd_dir(&seed, o);
            for (int j = 0; j < 3; j++)
                o[j] = 1.5 + 6 * o[j];
            rnd_dir(&seed, d);
            CsgSpans a = shoot(wm, &s1, o, d), b = shoot(wq, &s2, o, d);
            assert_same_spans(a, b, csg_kind_name(ops[k]));
        }
        csg_world_free(wm);
        csg_world_free(wq);
    }
    csg_scratch_fini(&s1);
    csg_scratch_fini(&s2);
}

Test(mesh, cut_face_normal_is_flipped)
{
    /* sphere minus the cube mesh: the cut face at x = 0 faces -x... into the cube */
    CsgWorld *w = world_of(op2(CSG_DIFFERENCE, sphere(2), cube_mesh()));
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    double o[3] = {-5, 0.5, 0.5}, d[3] = {1, 0, 0};
    CsgSpans sp = shoot(w, &s, o, d);
    cr_assert_eq(sp.count, 2, "the sphere before and after the cube");
    cr_assert_float_eq(sp.items[0].out.t, 5.0, 1e-12);  /* leaves the solid at the cube */
    double p[3] = {0, 0.5, 0.5}, n[3];
    csg_end_normal(&sp.items[0].out, p, n);
    cr_assert_float_eq(n[0], 1.0, 1e-12, "the cut face points out of the result, +x");
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* ---- inside and intervals ----------------------------------------------------------------- */

Test(mesh, inside_agrees_with_intervals)
{
    Gen g = {0};
    gen_torus(&g, 2, 0.75, 48, 24);
    CsgWorld *w = world_of(gen_node(&g));
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    uint64_t seed = 7;
    int tested = 0;
    for (int i = 0; i < 3000; i++) {
        double o[3], d[3], aim[3];
        rnd_dir(&seed, o);
        for (int j = 0; j < 3; j++)
            o[j] *= 5;
        double ang = 2 * M_PI * rnd(&seed);  /* aim at the tube's core circle */
        aim[0] = 2 * cos(ang);
        aim[1] = 2 * sin(ang);
        aim[2] = 0;
        for (int j = 0; j < 3; j++)
            d[j] = aim[j] - o[j];
        CsgSpans sp = shoot(w, &s, o, d);
        cr_assert(sp.count <= 2, "a line meets a torus's solid at most twice");
        for (size_t k = 0; k < sp.count; k++) {
            const CsgInterval *iv = &sp.items[k];
            cr_assert_lt(iv->in.t, iv->out.t);
            if (k + 1 < sp.count)
                cr_assert_lt(iv->out.t, sp.items[k + 1].in.t, "sorted, disjoint");
            double tm = (iv->in.t + iv->out.t) / 2, p[3];
            for (int j = 0; j < 3; j++)
                p[j] = o[j] + tm * d[j];
            cr_assert(csg_world_inside(w, p), "midpoint of an interval is inside");
            if (k + 1 < sp.count) {
                double tg = (iv->out.t + sp.items[k + 1].in.t) / 2;
                for (int j = 0; j < 3; j++)
                    p[j] = o[j] + tg * d[j];
                cr_assert_not(csg_world_inside(w, p), "midpoint of a gap is outside");
            }
            tested++;
        }
    }
    cr_assert_gt(tested, 3000, "every ray meets the tube");
    double hole[3] = {0, 0, 0}, tube[3] = {2, 0, 0};
    cr_assert_not(csg_world_inside(w, hole));
    cr_assert(csg_world_inside(w, tube));
    csg_scratch_fini(&s);
    csg_world_free(w);
    gen_free(&g);
}

Test(mesh, mirrored_and_inside_out_meshes_are_the_same_solid)
{
    const double mir[3][4] = {{-1, 0, 0, 1}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    const int inverted[] = {3, 2, 1, 0, -1, 0, 1, 5, 4, -1, 4, 5, 6, 7, -1, 1, 2, 6, 5, -1,
                            2, 3, 7, 6, -1, 3, 0, 4, 7, -1};
    CsgNode *cases[2] = {xform(mir, cube_mesh()), poly_node(cube_pts, 8, inverted, 30)};
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    for (int c = 0; c < 2; c++) {
        CsgWorld *w = world_of(cases[c]);
        double o[3] = {0.5, 0.5, -2}, d[3] = {0, 0, 1}, p[3] = {0.5, 0.5, 0}, n[3];
        CsgSpans sp = shoot(w, &s, o, d);
        cr_assert_eq(sp.count, 1, "case %d", c);
        cr_assert_float_eq(sp.items[0].in.t, 2.0, 1e-12);
        csg_end_normal(&sp.items[0].in, p, n);
        cr_assert_float_eq(n[2], -1.0, 1e-12, "case %d: the bottom faces down", c);
        double in[3] = {0.5, 0.5, 0.5}, out[3] = {1.5, 0.5, 0.5};
        cr_assert(csg_world_inside(w, in));
        cr_assert_not(csg_world_inside(w, out));
        double err, vol = csg_world_volume(w, 20000, 1, &err);
        cr_assert_float_eq(vol, 1.0, 1e-12, "case %d: exact, by the divergence theorem", c);
        cr_assert_eq(err, 0.0);
        csg_world_free(w);
    }
    csg_scratch_fini(&s);
}

/* ---- BVH against brute force -------------------------------------------------------------- */

Test(mesh, bvh_matches_brute_force)
{
    Gen g = {0};
    gen_torus(&g, 2, 0.75, 40, 20);
    CsgWorld *w = world_of(gen_node(&g));
    const Mesh *m = w->root->prim->mesh;
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    uint64_t seed = 3;
    for (int i = 0; i < 3000; i++) {
        CsgRay r;
        rnd_dir(&seed, r.o);
        for (int j = 0; j < 3; j++)
            r.o[j] *= 4;
        rnd_dir(&seed, r.d);
        CsgSpans sp = shoot(w, &s, r.o, r.d);
        /* brute force: every triangle, hits sorted, winding sum */
        TriRay q;
        tri_ray_init(&q, &r);
        double ts[64];
        int sg[64], nh = 0;
        for (uint32_t k = 0; k < m->ntris; k++) {
            double t;
            int h = tri_hit(&q, &m->tris[k], &t, NULL);
            if (h) {
                cr_assert_lt(nh, 64);
                int j = nh++;
                for (; j > 0 && ts[j - 1] > t; j--) {
                    ts[j] = ts[j - 1];
                    sg[j] = sg[j - 1];
                }
                ts[j] = t;
                sg[j] = h;
            }
        }
        cr_assert_eq((size_t)nh, 2 * sp.count, "ray %d: %d hits, %zu intervals", i, nh,
                     sp.count);
        for (size_t k = 0; k < sp.count; k++) {
            cr_assert_eq(sp.items[k].in.t, ts[2 * k], "the same triangles, the same t");
            cr_assert_eq(sp.items[k].out.t, ts[2 * k + 1]);
            cr_assert(sg[2 * k] == 1 && sg[2 * k + 1] == -1, "in, then out");
        }
    }
    csg_scratch_fini(&s);
    csg_world_free(w);
    gen_free(&g);
}

/* ---- smooth shading ----------------------------------------------------------------------- */

static double angle_err(const double n[3], const double want[3])
{
    double c = n[0] * want[0] + n[1] * want[1] + n[2] * want[2];
    return acos(c > 1 ? 1 : c);
}

Test(mesh, crease_normals_follow_the_sphere)
{
    Gen g = {0};
    gen_sphere(&g, 1.0, 32, 16);
    CsgNode *flat = gen_node(&g), *smooth = gen_node(&g);
    smooth->u.poly.crease = 60;
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    double worst_flat = 0, worst_smooth = 0;
    CsgNode *cases[2] = {flat, smooth};
    for (int c = 0; c < 2; c++) {
        CsgWorld *w = world_of(cases[c]);
        uint64_t seed = 5;
        for (int i = 0; i < 500; i++) {
            double d[3], o[3];
            rnd_dir(&seed, d);
            for (int j = 0; j < 3; j++)
                o[j] = -3 * d[j];
            CsgSpans sp = shoot(w, &s, o, d);
            cr_assert_eq(sp.count, 1);
            double p[3], n[3], rad[3];
            for (int j = 0; j < 3; j++)
                p[j] = rad[j] = o[j] + sp.items[0].in.t * d[j];
            double l = sqrt(rad[0] * rad[0] + rad[1] * rad[1] + rad[2] * rad[2]);
            for (int j = 0; j < 3; j++)
                rad[j] /= l;
            csg_end_normal(&sp.items[0].in, p, n);
            double e = angle_err(n, rad);
            if (c == 0 && e > worst_flat) worst_flat = e;
            if (c == 1 && e > worst_smooth) worst_smooth = e;
        }
        csg_world_free(w);
    }
    /* flat facets are off by up to half a facet (~5.6 degrees); interpolated vertex normals
     * by much less */
    cr_assert_gt(worst_flat, 0.05);
    cr_assert_lt(worst_smooth, worst_flat / 3, "smooth %g vs flat %g", worst_smooth,
                 worst_flat);
    csg_scratch_fini(&s);
    gen_free(&g);
}

Test(mesh, given_normals_are_interpolated_and_creases_kept)
{
    /* the cube with a crease angle below 90 degrees stays flat-shaded */
    CsgNode *c = cube_mesh();
    c->u.poly.crease = 30;
    CsgWorld *w = world_of(c);
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    double o[3] = {0.9, 0.95, 3}, d[3] = {0, 0, -1}, p[3] = {0.9, 0.95, 1}, n[3];
    CsgSpans sp = shoot(w, &s, o, d);
    csg_end_normal(&sp.items[0].in, p, n);
    cr_assert_float_eq(n[2], 1.0, 1e-12, "a 90 degree edge is a crease");
    csg_world_free(w);
    /* given normals: each corner's normal points out from the cube's centre */
    CsgNode *g = cube_mesh();
    double *nv = csg_arena_alloc(&scene->arena, 24 * sizeof *nv);
    for (int i = 0; i < 24; i++)
        nv[i] = cube_pts[i] - 0.5;
    g->u.poly.normals = nv;
    w = world_of(g);
    sp = shoot(w, &s, o, d);
    csg_end_normal(&sp.items[0].in, p, n);
    /* on the top face the interpolation of (x-.5, y-.5, .5) is linear in x and y */
    double want[3] = {0.4, 0.45, 0.5}, l = sqrt(0.16 + 0.2025 + 0.25);
    for (int i = 0; i < 3; i++)
        cr_assert_float_eq(n[i], want[i] / l, 1e-12, "component %d", i);
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* ---- surfaces in the world ---------------------------------------------------------------- */

Test(mesh, open_mesh_is_a_surface_and_no_solid)
{
    const int open[] = {0, 1, 2, 3, -1, 4, 5, 1, 0, -1, 7, 6, 5, 4, -1, 5, 6, 2, 1, -1,
                        6, 7, 3, 2, -1};  /* the cube without its x = 0 side */
    CsgNode *n = poly_node(cube_pts, 8, open, 25);
    n->line = 12;
    CsgWorld *w = world_of(n);
    size_t nw;
    const CsgNode *at = NULL;
    const char *msg = csg_world_warning(w, 0, &nw, &at);
    cr_assert_eq(nw, 1);
    cr_assert(msg && strstr(msg, "edge 3 -> 0"), "%s", msg);
    cr_assert_eq(at, n, "the warning names its node");
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgRay r = {{-2, 0.5, 0.5}, {1, 0, 0}};
    CsgSpans sp;
    cr_assert_eq(csg_world_spans(w, &r, &s, NULL, &sp), 0);
    cr_assert_eq(sp.count, 0, "a surface has no inside");
    CsgEnd e;
    cr_assert(csg_world_first_hit(w, &r, 0, &s, NULL, &e));
    cr_assert_float_eq(e.t, 3.0, 1e-12, "through the open side to the far wall at x = 1");
    cr_assert(csg_world_occluded(w, &r, 0.1, 10, &s, NULL));
    cr_assert_not(csg_world_occluded(w, &r, 0.1, 2.5, &s, NULL));
    double inside[3] = {0.5, 0.5, 0.5};
    cr_assert_not(csg_world_inside(w, inside));
    csg_world_free(w);
    csg_scratch_fini(&s);
    /* as a solid it is an error that names the edge */
    CsgNode *m = poly_node(cube_pts, 8, open, 25);
    m->line = 3;
    CsgNode *root = op2(CSG_DIFFERENCE, sphere(2), m);
    set_roots(&root, 1);
    const char *err = NULL;
    w = csg_world_build(scene, &mem, &err);
    cr_assert(w);
    cr_assert(err && strstr(err, "edge 3 -> 0") && strstr(err, "difference()"), "%s",
              err ? err : "(none)");
    cr_assert_eq(csg_world_error_at(w), m, "the error names its node");
    csg_world_free(w);
}

Test(mesh, surface_is_nearer_than_the_solid_behind_it)
{
    const double sq[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const int path[] = {0, 1, 2, 3, -1};
    CsgNode *p = poly_node(sq, 4, path, 5);
    p->u.poly.polygon = true;
    const double up[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 3}};
    CsgNode *roots[2] = {sphere(1), xform(up, p)};
    set_roots(roots, 2);
    const char *err = NULL;
    CsgWorld *w = csg_world_build(scene, &mem, &err);
    cr_assert(w && !err);
    size_t nw;
    cr_assert_null(csg_world_warning(w, 0, &nw, NULL), "a polygon is meant to be a surface");
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    CsgRay r = {{0, 0, 10}, {0, 0, -1}};
    CsgEnd e;
    cr_assert(csg_world_first_hit(w, &r, 0, &s, NULL, &e));
    cr_assert_float_eq(e.t, 7.0, 1e-12, "the polygon at z = 3 first");
    double pt[3] = {0, 0, 3}, n[3];
    csg_end_normal(&e, pt, n);
    cr_assert_float_eq(fabs(n[2]), 1.0, 1e-12);
    cr_assert(csg_world_first_hit(w, &r, 7.5, &s, NULL, &e));
    cr_assert_float_eq(e.t, 9.0, 1e-12, "then the sphere");
    CsgRay miss = {{1.5, 0, 10}, {0, 0, -1}};
    cr_assert_not(csg_world_first_hit(w, &miss, 0, &s, NULL, &e), "beside both");
    csg_scratch_fini(&s);
    csg_world_free(w);
}

/* A corner at nan (lang lets 0/0 through) drops its triangles and nothing else; a mesh of
 * nothing but such corners builds to nothing. */
Test(mesh, nan_corners_drop_their_triangles)
{
    double pts[24];
    memcpy(pts, cube_pts, sizeof pts);
    pts[20] = (double)NAN;  /* point 6's z */
    CsgWorld *w = world_of(poly_node(pts, 8, cube_faces, 30));
    uint32_t nt = w->root->prim->mesh->ntris;  /* point 6 is in 3 quads, 1 or 2 triangles each */
    cr_assert(nt >= 6 && nt <= 9, "the triangles at point 6 are gone: %u of 12 left", nt);
    CsgScratch s;
    csg_scratch_init(&s, &mem);
    double o[3] = {0.25, 0.25, -1}, d[3] = {0, 0, 1};
    CsgSpans sp = shoot(w, &s, o, d);
    for (size_t i = 0; i < sp.count; i++)
        cr_assert(isfinite(sp.items[i].in.t) && isfinite(sp.items[i].out.t));
    csg_scratch_fini(&s);
    csg_world_free(w);
    const double bad[] = {(double)NAN, 0, 0, 1, 0, 0, 0, 1, 0};
    const int tri[] = {0, 1, 2, -1};
    CsgNode *n = poly_node(bad, 3, tri, 4);
    CsgNode *root = n;
    set_roots(&root, 1);
    const char *err = NULL;
    w = csg_world_build(scene, &mem, &err);
    cr_assert(w && !err);
    cr_assert_null(w->root, "nothing to build");
    csg_world_free(w);
}
