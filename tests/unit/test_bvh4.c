/* test_bvh4.c - the 4-wide BVH's box tests (kernel.h: bvh4_hit in SSE2 or plain C,
 * shadow_hit4, and their AVX forms) against the binary tree's node test, bvh_node_hit, on
 * random boxes and rays: axial rays, rays in a face plane, flat boxes, shared faces, unused
 * slots, infinite windows.  A box must be crossed exactly when the binary test says so, with
 * the same entry (the first hit orders by it; the SSE2 max may give -0 where the binary
 * test gives +0, which compares equal), and the AVX forms must give the SSE2 forms' answer
 * bit for bit. */
#include <criterion/criterion.h>

#include "kernel.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { NODES = 2000, RAYS = 300 };

static double urand(unsigned *seed) { return (double)rand_r(seed) / RAND_MAX; }

/* A coordinate on a coarse grid half the time, so faces coincide and rays start in them. */
static double coord(unsigned *seed, double scale)
{
    double x = (urand(seed) * 2 - 1) * scale;
    return rand_r(seed) % 2 ? round(x * 2) / 2 : x;
}

static void random_node(unsigned *seed, Bvh4Node *n)
{
    memset(n, 0, sizeof *n);
    n->n = (uint8_t)(1 + rand_r(seed) % 4);
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < 3; i++) {
            double a = coord(seed, 4), b = rand_r(seed) % 8 ? coord(seed, 4) : a; /* flat */
            n->bb[i][k] = k < n->n ? fmin(a, b) : CSG_INF;
            n->bb[3 + i][k] = k < n->n ? fmax(a, b) : -CSG_INF;
        }
}

/* A direction component: zero (an axial ray) a quarter of the time, tiny or huge now and
 * then, never subnormal (its inverse would overflow on a non-axial ray). */
static double dir(unsigned *seed)
{
    switch (rand_r(seed) % 8) {
    case 0: case 1: return 0.0;
    case 2: return (rand_r(seed) % 2 ? 1 : -1) * 1e-12;
    case 3: return (rand_r(seed) % 2 ? 1 : -1) * 1e12;
    default: return urand(seed) * 2 - 1;
    }
}

/* A ray whose origin lies, on some axes, in a face plane of n's first box. */
static void random_ray(unsigned *seed, const Bvh4Node *n, CsgRay *r)
{
    for (int i = 0; i < 3; i++) {
        r->o[i] = coord(seed, 6);
        if (rand_r(seed) % 4 == 0)
            r->o[i] = n->bb[rand_r(seed) % 2 ? i : 3 + i][0];
        r->d[i] = dir(seed);
    }
    if (r->d[0] == 0 && r->d[1] == 0 && r->d[2] == 0)
        r->d[rand_r(seed) % 3] = 1;
}

static void random_window(unsigned *seed, double *tmin, double *tmax)
{
    double a = coord(seed, 10), b = coord(seed, 10);
    *tmin = fmin(a, b);
    *tmax = fmax(a, b);
    switch (rand_r(seed) % 4) {
    case 0: *tmin = -CSG_INF; *tmax = CSG_INF; break;
    case 1: *tmax = CSG_INF; break;
    default: break;
    }
}

/* The binary tree's answer for slot k: crossed within the window, and the entry. */
static bool ref_hit(const Bvh4Node *n, int k, const KRay *kr, double tmin, double tmax,
                    double *t0)
{
    BvhNode b;
    for (int j = 0; j < 6; j++)
        b.bb[j] = n->bb[j][k];
    double t1;
    return k < n->n && bvh_node_hit(&b, kr, t0, &t1) && t1 >= tmin && *t0 <= tmax;
}

#if KERNEL_AVX
static bool same(double a, double b) { return !memcmp(&a, &b, sizeof a); }

__attribute__((target("avx")))
static unsigned hit_avx(const Bvh4Node *n, const Bvh4Ray *w, const KRay *kr, double tmin,
                        double tmax, double t0[4])
{
    Bvh4Ray4 v;
    bvh4_ray4(kr, &v);
    return bvh4_hit_avx(n, &v, tmin, tmax, w->oct, t0);
}

__attribute__((target("avx")))
static unsigned shadow_avx(const Bvh4Node *n, const KRay *kr, double tmin, double tmax,
                           unsigned oct)
{
    Bvh4Ray4 v;
    bvh4_ray4(kr, &v);
    return bvh4_hit_avx(n, &v, tmin, tmax, oct, NULL);
}
#endif

/* Every form of the wide test on one node, ray and window, against ref_hit. */
static void check_one(const Bvh4Node *n, const CsgRay *r, double tmin, double tmax,
                      long *axial)
{
    KRay kr;
    kray_init(&kr, r);
    Bvh4Ray w = bvh4_ray(&kr);
    double t0[4], ref[4];
    unsigned want = 0;
    for (int k = 0; k < 4; k++)
        want |= (unsigned)ref_hit(n, k, &kr, tmin, tmax, &ref[k]) << k;
    *axial += kr.axial;
    unsigned m = bvh4_hit(n, &w, tmin, tmax, t0);
    cr_assert_eq(m, want, "bvh4_hit %x, binary test %x", m, want);
    for (int k = 0; k < 4; k++)
        if (want >> k & 1)
            cr_assert(t0[k] == ref[k], "entry %d: %a, binary %a", k, t0[k], ref[k]);
#ifdef __SSE2__
    if (!kr.axial) {
        unsigned s = shadow_hit4(n, &w, _mm_set1_pd(tmin), _mm_set1_pd(tmax), w.oct);
        cr_assert_eq(s, want, "shadow_hit4 %x, binary test %x", s, want);
    }
#endif
#if KERNEL_AVX
    if (kernel_avx() && !kr.axial) {
        double a0[4];
        unsigned a = hit_avx(n, &w, &kr, tmin, tmax, a0);
        cr_assert_eq(a, want, "bvh4_hit_avx %x, binary test %x", a, want);
        for (int k = 0; k < 4; k++)
            cr_assert(same(a0[k], t0[k]), "avx entry %d: %a, bvh4_hit %a", k, a0[k], t0[k]);
        unsigned s = shadow_avx(n, &kr, tmin, tmax, w.oct);
        cr_assert_eq(s, want, "bvh4_hit_avx without entries %x, binary test %x", s, want);
    }
#endif
}

Test(bvh4, wide_box_tests_match_the_binary_test)
{
    unsigned seed = 20261214;
    long axial = 0, total = 0;
    for (int i = 0; i < NODES; i++) {
        Bvh4Node n;
        random_node(&seed, &n);
        for (int j = 0; j < RAYS; j++, total++) {
            CsgRay r;
            double tmin, tmax;
            random_ray(&seed, &n, &r);
            random_window(&seed, &tmin, &tmax);
            check_one(&n, &r, tmin, tmax, &axial);
        }
    }
    /* both paths were taken */
    cr_assert(axial > total / 10 && axial < total - total / 10, "%ld axial of %ld", axial,
              total);
#if KERNEL_AVX
    if (!kernel_avx())  /* said, not silent: the AVX forms were not exercised (nor are they used) */
        cr_log_warn("this CPU has no AVX: only the SSE2 and plain box tests were checked");
#endif
}

/* A ray along a face plane, and through an edge and a corner, for every octant and each of
 * the boxes sharing those faces. */
Test(bvh4, rays_in_face_planes_and_through_edges)
{
    Bvh4Node n;
    memset(&n, 0, sizeof n);
    n.n = 4;
    static const double lo[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 1}};
    for (int k = 0; k < 4; k++)
        for (int i = 0; i < 3; i++) {
            n.bb[i][k] = lo[k][i];
            n.bb[3 + i][k] = lo[k][i] + 1;
        }
    static const double o[][3] = {{1, 0.5, -3}, {1, 1, -3}, {0, 0, -3}, {2, 2, -3},
                                  {-3, 1, 1}, {0.5, -3, 2}, {1, 1, 1}};
    long axial = 0;
    for (size_t i = 0; i < sizeof o / sizeof o[0]; i++)
        for (unsigned oct = 0; oct < 8; oct++)
            for (int zero = 0; zero < 2; zero++) {
                CsgRay r = {{o[i][0], o[i][1], o[i][2]},
                            {oct & 1 ? -0.25 : 0.25, oct & 2 ? -0.5 : 0.5, oct & 4 ? -1 : 1}};
                if (zero)
                    r.d[i % 3] = 0;
                check_one(&n, &r, -CSG_INF, CSG_INF, &axial);
                check_one(&n, &r, 0, CSG_INF, &axial);
                check_one(&n, &r, 2, 2, &axial);
            }
}
