/* render.c - the image loop: tiles handed out from an atomic counter to N pthreads, each
 * with its own tracer (kernel scratch, counters); pixel sampling without anti-aliasing (one
 * ray through the centre, as POV-Ray's -A), with N x N jittered supersampling, or adaptive
 * (centres first, then N x N more where neighbours differ).  Every sample depends only on
 * its pixel, so the image is the same for any thread count.  The driver's progress callback
 * is called from the calling thread while workers trace. */
#include "render_int.h"

#include <errno.h>
#include <pthread.h>
#include <stdatomic.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

typedef struct Job Job;

/* One per thread, each on its own cache lines: the tracer's counters change on every ray,
 * and two threads writing one line would slow each other down (false sharing). */
typedef struct Worker {
    _Alignas(64) Job *job;
    Tracer t;
    CsgMem mem;                 /* this thread's own counter: CsgMem is not thread-safe */
    atomic_uint_fast64_t rays;  /* published after each tile, for the progress line */
    pthread_t th;
} Worker;

struct Job {
    const Setup *s;
    const RenderOptions *o;
    RenderImage *img;
    int pass;                   /* 0: every pixel; 1: adaptive refinement */
    float *first;               /* pass 1 reads the pass-0 colours from here */
    int tiles_x, tiles_y, ntiles;
    atomic_uint next;           /* the next tile to hand out */
    atomic_uint_fast64_t done;  /* pixels finished, over all passes */
    uint64_t total;
    Worker *w;                  /* nw of them, 64-byte aligned inside w_block */
    void *w_block;
    size_t w_bytes;
    int nw;
    pthread_mutex_t lock;
    pthread_cond_t cond;
    int finished;
};

void render_options_init(RenderOptions *o)
{
    memset(o, 0, sizeof *o);
    o->width = 800;
    o->height = 600;
    o->aa = RENDER_AA_OFF;
    o->aa_n = RENDER_AA_N_DEFAULT;
    o->aa_threshold = RENDER_AA_THRESHOLD_DEFAULT;
    o->max_trace_level = RENDER_TRACE_LEVEL_DEFAULT;
    o->adc_bailout = RENDER_ADC_BAILOUT;
}

int render_options_check(const RenderOptions *o, RenderDiag *d)
{
    if (o->width < 1 || o->height < 1 || o->width > RENDER_MAX_SIDE ||
        o->height > RENDER_MAX_SIDE)
        return rdiag_error(d, RENDER_EX_USAGE, "image size %dx%d: each side must be 1 to %d "
                           "pixels", o->width, o->height, RENDER_MAX_SIDE);
    if ((uint64_t)o->width * (uint64_t)o->height > RENDER_MAX_PIXELS)
        return rdiag_error(d, RENDER_EX_USAGE, "image size %dx%d: more than %llu pixels",
                           o->width, o->height, (unsigned long long)RENDER_MAX_PIXELS);
    if (o->threads < 0 || o->threads > 1024)
        return rdiag_error(d, RENDER_EX_USAGE, "%d threads: give 1 to 1024 (0: every core)",
                           o->threads);
    if (o->aa != RENDER_AA_OFF && (o->aa_n < 2 || o->aa_n > RENDER_AA_N_MAX))
        return rdiag_error(d, RENDER_EX_USAGE, "anti-aliasing with %d samples per side: give "
                           "2 to %d", o->aa_n, RENDER_AA_N_MAX);
    if (!(o->aa_threshold >= 0) || !isfinite(o->aa_threshold))
        return rdiag_error(d, RENDER_EX_USAGE, "the anti-aliasing threshold must be a "
                           "number >= 0");
    if (o->max_trace_level < 1 || o->max_trace_level > RENDER_TRACE_LEVEL_MAX)
        return rdiag_error(d, RENDER_EX_USAGE, "max trace level %d: give 1 to %d",
                           o->max_trace_level, RENDER_TRACE_LEVEL_MAX);
    if (!(o->adc_bailout >= 0) || !isfinite(o->adc_bailout))
        return rdiag_error(d, RENDER_EX_USAGE, "adc bailout must be a number >= 0");
    return RENDER_OK;
}

static double now(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* ---- sampling -------------------------------------------------------------------------- */

/* A fixed hash (splitmix64's finaliser) of a sample's identity: jitter is a function of the
 * pixel and the sample alone, never of a generator's state, so threads cannot change it. */
static double jitter(uint64_t key)
{
    uint64_t z = key + 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (double)(z >> 11) * 0x1p-53;
}

/* One camera ray through image position (x, y) in pixels from the top-left corner. */
static void sample_at(Worker *w, double x, double y, Sample *out)
{
    const Setup *s = w->job->s;
    CsgRay r;
    camera_ray(s->cam, x / s->width - 0.5, screen_y0(y, s->height), &r);
    trace_camera_ray(&w->t, &r, out);
}

/* The sum of n x n jittered samples of pixel (i, j) into sum; aux from the cell holding the
 * centre. */
static void sample_grid(Worker *w, int i, int j, double sum[3], Sample *aux)
{
    int n = w->job->o->aa_n;
    uint64_t base = ((uint64_t)(uint32_t)j << 32 | (uint32_t)i) * 1024u;
    for (int b = 0; b < n; b++)
        for (int a = 0; a < n; a++) {
            uint64_t key = (base + (uint64_t)(b * n + a)) * 2u;
            Sample sm;
            sample_at(w, i + (a + jitter(key)) / n, j + (b + jitter(key + 1)) / n, &sm);
            for (int k = 0; k < 3; k++)
                sum[k] += sm.rgb[k];
            if (a == n / 2 && b == n / 2)
                *aux = sm;
        }
}

static void store(RenderImage *img, size_t at, const Sample *sm, const double rgb[3])
{
    for (int k = 0; k < 3; k++)
        img->rgb[3 * at + k] = (float)rgb[k];
    if (img->depth)
        img->depth[at] = (float)sm->depth;
    if (img->normal)
        for (int k = 0; k < 3; k++)
            img->normal[3 * at + k] = (float)sm->normal[k];
    if (img->id)
        img->id[at] = sm->id;
}

static void pixel_first(Worker *w, int i, int j)
{
    const Job *jb = w->job;
    size_t at = (size_t)j * (size_t)jb->s->width + (size_t)i;
    Sample sm;
    if (jb->o->aa == RENDER_AA_GRID) {
        double sum[3] = {0, 0, 0};
        sample_grid(w, i, j, sum, &sm);
        double nn = (double)jb->o->aa_n * jb->o->aa_n;
        for (int k = 0; k < 3; k++)
            sum[k] /= nn;
        store(jb->img, at, &sm, sum);
        return;
    }
    sample_at(w, i + 0.5, j + 0.5, &sm);
    store(jb->img, at, &sm, sm.rgb);
}

/* A channel as it will be seen, 0..1, for comparing neighbours. */
static double seen(float v)
{
    return render_encode_srgb((double)v) / 255.0;
}

static bool differs(const float *a, const float *b, double threshold)
{
    double s = 0;
    for (int k = 0; k < 3; k++)
        s += fabs(seen(a[k]) - seen(b[k]));
    return s > threshold;
}

/* Adaptive refinement: a pixel that differs from a 4-neighbour (in the pass-0 colours) gets
 * n x n jittered samples, averaged with its centre sample. */
static void pixel_refine(Worker *w, int i, int j)
{
    const Job *jb = w->job;
    int W = jb->s->width, H = jb->s->height;
    size_t at = (size_t)j * (size_t)W + (size_t)i;
    const float *c = jb->first + 3 * at;
    double th = jb->o->aa_threshold;
    bool edge = (i > 0 && differs(c, c - 3, th)) || (i + 1 < W && differs(c, c + 3, th)) ||
                (j > 0 && differs(c, c - 3 * (size_t)W, th)) ||
                (j + 1 < H && differs(c, c + 3 * (size_t)W, th));
    if (!edge)
        return;
    double sum[3] = {(double)c[0], (double)c[1], (double)c[2]};
    Sample aux;
    sample_grid(w, i, j, sum, &aux);
    double nn = (double)jb->o->aa_n * jb->o->aa_n + 1.0;
    for (int k = 0; k < 3; k++)
        jb->img->rgb[3 * at + k] = (float)(sum[k] / nn);
}

/* ---- tiles and threads ----------------------------------------------------------------- */

/* PREFETCHW, which fetches a cache line to be written (a NOP on x86-64 CPUs without it). */
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define FOR_WRITING __attribute__((target("prfchw")))
#else
#define FOR_WRITING
#endif

/* The commonest first pass, one centre sample per pixel into the colour plane alone: what
 * pixel_first and sample_at do for it (the same x0, y0 and ray), with their per-pixel
 * branches on the options taken once per tile and each column's x0 computed once. */
FOR_WRITING static void tile_plain(Worker *w, int x0, int y0, int x1, int y1)
{
    const Setup *s = w->job->s;
    const RenderCamera *cam = s->cam;
    float *rgb = w->job->img->rgb;
    double xs[RENDER_TILE], col[RENDER_TILE][3];
    for (int i = x0; i < x1; i++) {
        xs[i - x0] = (i + 0.5) / s->width - 0.5;
        camera_col(cam, xs[i - x0], col[i - x0]);
    }
    if (!cam->orthographic) {
        /* a tile whose rays all miss the solids' bounds: the background, without the rays
         * (the corners' directions span every pixel's: each is affine in x and y) */
        double corner[4][3], ylo = screen_y0(y0 + 0.5, s->height),
               yhi = screen_y0(y1 - 0.5, s->height);
        const double *cx[4] = {col[0], col[x1 - 1 - x0], col[x1 - 1 - x0], col[0]};
        const double cy[4] = {ylo, ylo, yhi, yhi};
        for (int k = 0; k < 4; k++)
            for (int a = 0; a < 3; a++)
                corner[k][a] = cx[k][a] + cy[k] * cam->up[a];
        const double *const q[4] = {corner[0], corner[1], corner[2], corner[3]};
        if (trace_cone_misses(&w->t, cam->location, q, (x1 - x0) * (y1 - y0))) {
            for (int j = y0; j < y1; j++)
                for (int i = x0; i < x1; i++)
                    for (int k = 0; k < 3; k++)
                        rgb[3 * ((size_t)j * (size_t)s->width + (size_t)i) + (size_t)k] =
                            (float)s->background[k];
            return;
        }
    }
    for (int j = y0; j < y1; j++) {
        double ys = screen_y0(j + 0.5, s->height);
        CsgRay r[RENDER_TILE];
        float *out[RENDER_TILE];
        for (int i = x0; i < x1; i++) {
            if (cam->orthographic)
                camera_ray(cam, xs[i - x0], ys, &r[i - x0]);
            else
                camera_ray_col(cam, col[i - x0], ys, &r[i - x0]);
            out[i - x0] = rgb + 3 * ((size_t)j * (size_t)s->width + (size_t)i);
        }
        if (j + 1 < y1) {
            /* the next row's pixels, fetched for writing while this row is traced: with
             * two threads the lines are often the other core's (it cleared the image, or
             * drew the tile above), and waiting for them at the store cost 3-4% */
            const char *next = (const char *)(out[0] + 3 * (size_t)s->width);
            for (int b = 0; b < 12 * (x1 - x0) + 64; b += 64)
                __builtin_prefetch(next + b, 1, 3);
        }
        trace_camera_row(&w->t, r, x1 - x0, out);
    }
}

static void do_tile(Worker *w, int k)
{
    Job *jb = w->job;
    /* tiles column by column: the tiles threads draw at the same time lie one above the
     * other and share no cache line of the image, where side by side each row's boundary
     * line went back and forth between the cores (the rows are not 64-byte aligned) */
    int x0 = (k / jb->tiles_y) * RENDER_TILE, y0 = (k % jb->tiles_y) * RENDER_TILE;
    int x1 = x0 + RENDER_TILE < jb->s->width ? x0 + RENDER_TILE : jb->s->width;
    int y1 = y0 + RENDER_TILE < jb->s->height ? y0 + RENDER_TILE : jb->s->height;
    if (jb->pass == 0 && jb->o->aa != RENDER_AA_GRID && !jb->s->want_aux)
        tile_plain(w, x0, y0, x1, y1);
    else
        for (int j = y0; j < y1; j++)
            for (int i = x0; i < x1; i++) {
                if (jb->pass == 0)
                    pixel_first(w, i, j);
                else
                    pixel_refine(w, i, j);
            }
    const Tracer *t = &w->t;
    atomic_store_explicit(&w->rays, t->camera_rays + t->shadow_rays + t->reflected_rays,
                          memory_order_relaxed);
    atomic_fetch_add_explicit(&jb->done, (uint64_t)(x1 - x0) * (uint64_t)(y1 - y0),
                              memory_order_relaxed);
}

static void *work(void *arg)
{
    Worker *w = arg;
    Job *jb = w->job;
    for (;;) {
        unsigned k = atomic_fetch_add_explicit(&jb->next, 1u, memory_order_relaxed);
        if (k >= (unsigned)jb->ntiles)
            break;
        do_tile(w, (int)k);
    }
    pthread_mutex_lock(&jb->lock);
    jb->finished++;
    pthread_cond_signal(&jb->cond);
    pthread_mutex_unlock(&jb->lock);
    return NULL;
}

static void report(Job *jb, double t0)
{
    if (!jb->o->progress)
        return;
    RenderProgress p;
    p.done = atomic_load_explicit(&jb->done, memory_order_relaxed);
    p.total = jb->total;
    p.rays = 0;
    for (int i = 0; i < jb->nw; i++)
        p.rays += atomic_load_explicit(&jb->w[i].rays, memory_order_relaxed);
    p.seconds = now(CLOCK_MONOTONIC) - t0;
    jb->o->progress(jb->o->progress_ctx, &p);
}

/* Runs one pass over every tile on the workers; the calling thread waits, reporting
 * progress.  A thread that cannot be started leaves its share to the others. */
static void run_pass(Job *jb, double t0)
{
    atomic_store(&jb->next, 0u);
    jb->finished = 0;
    int started = 0;
    bool ok[1024];
    /* stacks for the kernel's recursive walks of trees CSG_MAX_DEPTH deep (reserved, not
     * committed: pages are touched only as deep as the tree goes) */
    pthread_attr_t attr;
    bool init = pthread_attr_init(&attr) == 0;
    bool big = init && pthread_attr_setstacksize(&attr, (size_t)RENDER_STACK_MIB << 20) == 0;
    for (int i = 0; i < jb->nw; i++) {
        ok[i] = pthread_create(&jb->w[i].th, big ? &attr : NULL, work, &jb->w[i]) == 0;
        started += ok[i];
    }
    if (init)
        pthread_attr_destroy(&attr);
    if (started == 0) {  /* no threads at all: trace here */
        work(&jb->w[0]);
        return;
    }
    pthread_mutex_lock(&jb->lock);
    while (jb->finished < started) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        long ns = ts.tv_nsec + (long)(RENDER_PROGRESS_PERIOD * 1e9);
        ts.tv_sec += ns / 1000000000L;
        ts.tv_nsec = ns % 1000000000L;
        if (pthread_cond_timedwait(&jb->cond, &jb->lock, &ts) == ETIMEDOUT) {
            pthread_mutex_unlock(&jb->lock);
            report(jb, t0);
            pthread_mutex_lock(&jb->lock);
        }
    }
    pthread_mutex_unlock(&jb->lock);
    for (int i = 0; i < jb->nw; i++)
        if (ok[i])
            pthread_join(jb->w[i].th, NULL);
}

/* ---- the image ------------------------------------------------------------------------- */

void render_image_fini(RenderImage *img)
{
    size_t n = (size_t)img->width * (size_t)img->height;
    csg_mem_free(img->mem, img->rgb, 3 * n * sizeof *img->rgb);
    csg_mem_free(img->mem, img->depth, n * sizeof *img->depth);
    csg_mem_free(img->mem, img->normal, 3 * n * sizeof *img->normal);
    csg_mem_free(img->mem, img->id, n * sizeof *img->id);
    memset(img, 0, sizeof *img);
}

static int image_alloc(RenderImage *img, const RenderOptions *o)
{
    memset(img, 0, sizeof *img);
    img->width = o->width;
    img->height = o->height;
    img->mem = o->mem;
    size_t n = (size_t)o->width * (size_t)o->height;
    img->rgb = csg_mem_realloc(o->mem, NULL, 0, 3 * n * sizeof *img->rgb);
    bool ok = img->rgb != NULL;
    if (ok && o->depth)
        ok = (img->depth = csg_mem_realloc(o->mem, NULL, 0, n * sizeof *img->depth)) != NULL;
    if (ok && o->normals)
        ok = (img->normal = csg_mem_realloc(o->mem, NULL, 0, 3 * n * sizeof *img->normal));
    if (ok && o->ids)
        ok = (img->id = csg_mem_realloc(o->mem, NULL, 0, n * sizeof *img->id)) != NULL;
    if (!ok) {
        render_image_fini(img);
        return -1;
    }
    /* touched here, before tracing starts: a deterministic start, and the page faults of a
     * fresh buffer are not counted as trace time (POV-Ray allocates its image first too) */
    memset(img->rgb, 0, 3 * n * sizeof *img->rgb);
    if (img->depth)
        memset(img->depth, 0, n * sizeof *img->depth);
    if (img->normal)
        memset(img->normal, 0, 3 * n * sizeof *img->normal);
    if (img->id)
        memset(img->id, 0, n * sizeof *img->id);
    return 0;
}

static int thread_count(const RenderOptions *o, int ntiles)
{
    long n = o->threads;
    if (n <= 0) {
        n = sysconf(_SC_NPROCESSORS_ONLN);
        if (n < 1)
            n = 1;
    }
    if (n > 1024)
        n = 1024;
    if (n > ntiles)
        n = ntiles;
    return (int)n;
}

/* Warnings about a scene that renders but may not show what was meant. */
static void check_scene(const Setup *s, const CsgWorld *w, RenderDiag *d)
{
    CsgBox b = csg_world_bounds(w);
    if (b.lo[0] > b.hi[0] || b.lo[1] > b.hi[1] || b.lo[2] > b.hi[2]) {
        rdiag_warn(d, "the scene has no solids: the image shows only the background");
        return;
    }
    if (csg_world_inside(w, s->cam->location))
        rdiag_warn(d, "the camera is inside a solid: the image shows the solid from within");
    for (size_t i = 0; i < s->nlights; i++) {
        const Light *l = &s->lights[i];
        if (!l->parallel && !l->shadowless && csg_world_enclosed(w, l->pos))
            rdiag_warn_at(d, l->at, "light %zu at [%g, %g, %g] is inside a solid: it casts "
                          "light only inside it", i + 1, l->pos[0], l->pos[1], l->pos[2]);
    }
}

static void sum_stats(const Job *jb, RenderStats *st)
{
    memset(st, 0, sizeof *st);
    st->width = jb->s->width;
    st->height = jb->s->height;
    st->threads = jb->nw;
    st->pixels = (uint64_t)st->width * (uint64_t)st->height;
    for (int i = 0; i < jb->nw; i++) {
        const Tracer *t = &jb->w[i].t;
        st->camera_rays += t->camera_rays;
        st->reflected_rays += t->reflected_rays;
        st->shadow_rays += t->shadow_rays;
        st->shadow_blocked += t->shadow_blocked;
        st->kernel.rays += t->kst.rays;
        st->kernel.box_tests += t->kst.box_tests;
        st->kernel.prim_tests += t->kst.prim_tests;
        st->kernel.csg_evals += t->kst.csg_evals;
    }
    st->samples = st->camera_rays;
}

static void trace_all(Job *jb, RenderStats *st)
{
    double t0 = now(CLOCK_MONOTONIC), c0 = now(CLOCK_PROCESS_CPUTIME_ID);
    size_t n = (size_t)jb->s->width * (size_t)jb->s->height;
    jb->pass = 0;
    run_pass(jb, t0);
    if (jb->o->aa == RENDER_AA_ADAPTIVE && jb->first) {
        memcpy(jb->first, jb->img->rgb, 3 * n * sizeof *jb->first);
        jb->pass = 1;
        run_pass(jb, t0);
    }
    report(jb, t0);
    sum_stats(jb, st);
    st->trace_seconds = now(CLOCK_MONOTONIC) - t0;
    st->cpu_seconds = now(CLOCK_PROCESS_CPUTIME_ID) - c0;
}

/* The job for options o: tiles, workers (each with its own scratch), the pass-0 copy for
 * adaptive anti-aliasing.  Returns -1 when out of memory, with nothing left allocated. */
static int job_init(Job *jb, const Setup *su, const RenderOptions *o, RenderImage *img)
{
    memset(jb, 0, sizeof *jb);
    jb->s = su;
    jb->o = o;
    jb->img = img;
    jb->tiles_x = (o->width + RENDER_TILE - 1) / RENDER_TILE;
    jb->tiles_y = (o->height + RENDER_TILE - 1) / RENDER_TILE;
    jb->ntiles = jb->tiles_x * jb->tiles_y;
    jb->nw = thread_count(o, jb->ntiles);
    size_t n = (size_t)o->width * (size_t)o->height;
    jb->total = (uint64_t)n * (o->aa == RENDER_AA_ADAPTIVE ? 2u : 1u);
    jb->w_bytes = (size_t)jb->nw * sizeof *jb->w + 64;
    jb->w_block = csg_mem_realloc(o->mem, NULL, 0, jb->w_bytes);
    if (o->aa == RENDER_AA_ADAPTIVE)
        jb->first = csg_mem_realloc(o->mem, NULL, 0, 3 * n * sizeof *jb->first);
    if (!jb->w_block || (o->aa == RENDER_AA_ADAPTIVE && !jb->first)) {
        csg_mem_free(o->mem, jb->w_block, jb->w_bytes);
        csg_mem_free(o->mem, jb->first, 3 * n * sizeof *jb->first);
        return -1;
    }
    jb->w = (Worker *)(((uintptr_t)jb->w_block + 63) & ~(uintptr_t)63);
    memset(jb->w, 0, (size_t)jb->nw * sizeof *jb->w);
    for (int i = 0; i < jb->nw; i++) {
        jb->w[i].job = jb;
        jb->w[i].t.s = su;
        csg_scratch_init(&jb->w[i].t.scratch, &jb->w[i].mem);
        for (int k = 0; k < 3; k++)
            csg_scratch_init(&jb->w[i].t.more[k], &jb->w[i].mem);
        atomic_init(&jb->w[i].rays, 0);
    }
    atomic_init(&jb->next, 0u);
    atomic_init(&jb->done, 0);
    pthread_mutex_init(&jb->lock, NULL);
    pthread_cond_init(&jb->cond, NULL);
    return 0;
}

static void job_fini(Job *jb)
{
    size_t n = (size_t)jb->o->width * (size_t)jb->o->height;
    pthread_cond_destroy(&jb->cond);
    pthread_mutex_destroy(&jb->lock);
    for (int i = 0; i < jb->nw; i++) {
        csg_scratch_fini(&jb->w[i].t.scratch);
        for (int k = 0; k < 3; k++)
            csg_scratch_fini(&jb->w[i].t.more[k]);
    }
    csg_mem_free(jb->o->mem, jb->w_block, jb->w_bytes);
    csg_mem_free(jb->o->mem, jb->first, 3 * n * sizeof *jb->first);
}

int render_image(const CsgScene *s, const CsgWorld *w, const RenderCamera *c,
                 const RenderOptions *o, RenderImage *out, RenderStats *stats, RenderDiag *d)
{
    memset(out, 0, sizeof *out);
    int rc = render_options_check(o, d);
    if (rc)
        return rc;
    size_t nl = s->nlights > 2 ? s->nlights : 2;
    Light *lights = csg_mem_realloc(o->mem, NULL, 0, nl * sizeof *lights);
    if (!lights)
        return rdiag_error(d, RENDER_EX_INTERNAL, "out of memory setting up the lights");
    Setup su;
    setup_scene(s, w, c, lights, &su);
    su.max_level = o->max_trace_level;
    su.adc = o->adc_bailout;
    su.width = o->width;
    su.height = o->height;
    su.want_aux = o->depth || o->normals || o->ids;
    check_scene(&su, w, d);
    Job jb;
    if (image_alloc(out, o) || job_init(&jb, &su, o, out)) {
        render_image_fini(out);
        csg_mem_free(o->mem, lights, nl * sizeof *lights);
        return rdiag_error(d, RENDER_EX_INTERNAL, "out of memory for a %dx%d image",
                           o->width, o->height);
    }
    RenderStats st;
    trace_all(&jb, &st);
    if (stats)
        *stats = st;
    bool failed = false;  /* a kernel query ran out of scratch: its pixel is wrong */
    for (int i = 0; i < jb.nw; i++)
        failed |= jb.w[i].t.scratch.failed || jb.w[i].t.more[0].failed ||
                  jb.w[i].t.more[1].failed || jb.w[i].t.more[2].failed;
    job_fini(&jb);
    csg_mem_free(o->mem, lights, nl * sizeof *lights);
    if (failed) {
        render_image_fini(out);
        return rdiag_error(d, RENDER_EX_INTERNAL, "out of memory for the ray queries' "
                           "interval lists");
    }
    return RENDER_OK;
}
