/* kernel.c - micro-benchmarks of the geometry kernel (issue 3), single core:
 *   1. ray against a general quadric: closed-form interval tests per second;
 *   2. the mean cost of a ray (first hit) through the BVH of a 10,000-sphere union.
 * Not a test: it prints figures for docs/performance.md.  Built by `make bench`. */
#include "kernel.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static uint64_t state = 88172645463325252ull;
static double rnd(void)
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return (double)(state >> 11) * 0x1p-53;
}

static CsgNode *leaf(CsgScene *s, CsgKind k)
{
    return csg_node_new(s, k);
}

static CsgNode *placed(CsgScene *s, CsgNode *kid, double x, double y, double z)
{
    CsgNode *t = csg_node_new(s, CSG_TRANSFORM);
    CsgMat4 *m = csg_arena_alloc(&s->arena, sizeof *m);
    csg_mat4_identity(m);
    m->m[0][3] = x;
    m->m[1][3] = y;
    m->m[2][3] = z;
    t->u.matrix = m;
    t->children = csg_arena_alloc(&s->arena, sizeof *t->children);
    t->children[0] = kid;
    t->count = 1;
    return t;
}

enum { NRAYS = 1 << 16 };

static long rounds;  /* 0: run each benchmark for a second */

static bool more(long done, double t0, double t1)
{
    return rounds ? done < rounds * NRAYS : t1 - t0 < 1.0;
}

/* M tests/s of the quadric test on the rays kr[0..NRAYS): prim_spans for form -1, else
 * prim_quadric_form's form; *hits counts the intervals. */
static double quadric_rate(const CsgPrim *p, const KRay *kr, int form, long *hits)
{
    CsgInterval out[2];
    long n = 0, tests = 0;
    double t0 = now(), t1;
    do {
        for (int i = 0; i < NRAYS; i++)
            n += form < 0 ? prim_spans(p, &kr[i], 0, 0, out)
                          : prim_quadric_form(form, p, kr[i].r.o, &kr[i], out);
        tests += NRAYS;
        t1 = now();
    } while (more(tests, t0, t1));
    *hits = n;
    return (double)tests / (t1 - t0) / 1e6;
}

static void bench_quadric(void)
{
    CsgMem mem = {0};
    CsgScene *s = csg_scene_new(&mem);
    CsgNode *q = leaf(s, CSG_QUADRIC);
    static const double coef[10] = {1, 2, -0.5, 0.3, 0.1, -0.2, 0.05, 0, 0.1, -1};
    q->u.quadric.coef = coef;
    CsgPrim p;
    CsgMat4 id;
    csg_mat4_identity(&id);
    const char *err = NULL;
    if (!prim_from_node(q, &id, &p, &err))
        return;
    CsgRay *rays = malloc(NRAYS * sizeof *rays);
    for (int i = 0; i < NRAYS; i++)
        for (int k = 0; k < 3; k++) {
            rays[i].o[k] = 6 * rnd() - 3;
            rays[i].d[k] = 2 * rnd() - 1;
        }
    KRay *kr = malloc(NRAYS * sizeof *kr);
    for (int i = 0; i < NRAYS; i++)
        kray_init(&kr[i], &rays[i]);
    long hits;
    double rate = quadric_rate(&p, kr, -1, &hits);
    /* which form prim_spans took (prim.c: chosen at run time) */
    CsgInterval out[2];
    bool avx = prim_quadric_form(1, &p, kr[0].r.o, &kr[0], out) >= 0;
    printf("| ray vs general quadric, 1 core | %.0f M tests/s | %s form (%ld intervals) |\n",
           rate, avx ? "AVX" : "plain C", hits);
    if (avx) {  /* and the plain form, which CPUs without AVX take */
        rate = quadric_rate(&p, kr, 0, &hits);
        printf("| ray vs general quadric, plain C form, 1 core | %.0f M tests/s | "
               "(%ld intervals) |\n", rate, hits);
    }
    free(rays);
    free(kr);
    csg_scene_free(s);
}

static void bench_spheres(void)
{
    CsgMem mem = {0};
    CsgScene *s = csg_scene_new(&mem);
    enum { N = 10000 };
    s->roots = csg_arena_alloc(&s->arena, N * sizeof *s->roots);
    for (int i = 0; i < N; i++) {
        CsgNode *sp = leaf(s, CSG_SPHERE);
        sp->u.sphere.r = 0.3 + 0.4 * rnd();
        double x = 100 * rnd() - 50, y = 100 * rnd() - 50, z = 100 * rnd() - 50;
        s->roots[i] = placed(s, sp, x, y, z);
    }
    s->count = N;
    const char *err = NULL;
    double tb = now();
    CsgWorld *w = csg_world_build(s, &mem, &err);
    tb = now() - tb;
    CsgScratch sc;
    csg_scratch_init(&sc, &mem);
    CsgRay *rays = malloc(NRAYS * sizeof *rays);
    for (int i = 0; i < NRAYS; i++) {
        /* camera-like rays: from outside the cloud towards it */
        double o[3] = {0, -150, 20}, t[3] = {100 * rnd() - 50, 0, 100 * rnd() - 50};
        for (int k = 0; k < 3; k++) {
            rays[i].o[k] = o[k];
            rays[i].d[k] = t[k] - o[k];
        }
        double l = sqrt(rays[i].d[0] * rays[i].d[0] + rays[i].d[1] * rays[i].d[1] +
                        rays[i].d[2] * rays[i].d[2]);
        for (int k = 0; k < 3; k++)
            rays[i].d[k] /= l;
    }
    CsgStats st = {0};
    CsgEnd h;
    long hits = 0, n = 0;
    double t0 = now(), t1;
    do {
        for (int i = 0; i < NRAYS; i++)
            hits += csg_world_first_hit(w, &rays[i], 1e-4, &sc, &st, &h);
        n += NRAYS;
        t1 = now();
    } while (more(n, t0, t1));
    /* which wide box test the walk took (kernel.h: chosen at run time) */
#if KERNEL_AVX
    const char *boxes = kernel_avx() ? "AVX" : "SSE2";
#elif defined(__SSE2__)
    const char *boxes = "SSE2";
#else
    const char *boxes = "plain C";
#endif
    printf("| first hit through the BVH of 10,000 spheres, 1 core | %.0f ns/ray | %.0f%% hit, "
           "%.1f box and %.1f sphere tests per ray, %s box tests; BVH built in %.0f ms |\n",
           (t1 - t0) / (double)n * 1e9, 100.0 * (double)hits / (double)n,
           (double)st.box_tests / (double)n, (double)st.prim_tests / (double)n, boxes, tb * 1e3);
    free(rays);
    csg_scratch_fini(&sc);
    csg_world_free(w);
    csg_scene_free(s);
}

/* usage: kernel [quadric|spheres [ROUNDS]]: one benchmark only, and with ROUNDS a fixed
 * number of rounds of 65536 rays instead of one second (for cachegrind and callgrind, whose
 * instruction and branch-miss counts do not depend on the machine's load). */
int main(int argc, char **argv)
{
    const char *only = argc > 1 ? argv[1] : NULL;
    rounds = argc > 2 ? atol(argv[2]) : 0;
    printf("| kernel benchmark | figure | notes |\n|---|---|---|\n");
    if (!only || !strcmp(only, "quadric"))
        bench_quadric();
    if (!only || !strcmp(only, "spheres"))
        bench_spheres();
    return 0;
}
