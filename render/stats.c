/* stats.c - render statistics laid out as POV-Ray prints them (pixels and samples, rays by
 * kind, shadow tests, the kernel's box / primitive / CSG counts with per-ray averages, and
 * the times of each stage), to a stream the driver chooses. */
#include "render_int.h"

static double per(uint64_t a, uint64_t b)
{
    return b ? (double)a / (double)b : 0.0;
}

static void line(FILE *f)
{
    fputs("----------------------------------------------------------------------------\n", f);
}

static void times(FILE *f, const char *what, double s)
{
    int h = (int)(s / 3600), m = (int)(s / 60) % 60;
    fprintf(f, "  %-16s %2d hours %2d minutes %2d seconds (%.3f seconds)\n", what, h, m,
            (int)s % 60, s);
}

void render_stats_print(const RenderStats *st, double parse_s, double build_s, FILE *f)
{
    uint64_t rays = st->camera_rays + st->shadow_rays + st->reflected_rays;
    fprintf(f, "Render Statistics\n");
    fprintf(f, "Image Resolution %d x %d\n", st->width, st->height);
    line(f);
    fprintf(f, "Pixels:  %15llu   Samples: %15llu   Smpls/Pxl: %.2f\n",
            (unsigned long long)st->pixels, (unsigned long long)st->samples,
            per(st->samples, st->pixels));
    fprintf(f, "Rays:    %15llu   (camera %llu, shadow %llu, reflected %llu)\n",
            (unsigned long long)rays, (unsigned long long)st->camera_rays,
            (unsigned long long)st->shadow_rays, (unsigned long long)st->reflected_rays);
    line(f);
    fprintf(f, "Kernel queries                   Count        Per ray\n");
    fprintf(f, "Bounding box tests     %15llu   %12.2f\n",
            (unsigned long long)st->kernel.box_tests, per(st->kernel.box_tests, rays));
    fprintf(f, "Primitive tests        %15llu   %12.2f\n",
            (unsigned long long)st->kernel.prim_tests, per(st->kernel.prim_tests, rays));
    fprintf(f, "CSG evaluations        %15llu   %12.2f\n",
            (unsigned long long)st->kernel.csg_evals, per(st->kernel.csg_evals, rays));
    line(f);
    fprintf(f, "Shadow Ray Tests: %15llu   Blocked: %15llu (%.1f%%)\n",
            (unsigned long long)st->shadow_rays, (unsigned long long)st->shadow_blocked,
            100.0 * per(st->shadow_blocked, st->shadow_rays));
    fprintf(f, "Reflected Rays:   %15llu\n", (unsigned long long)st->reflected_rays);
    line(f);
    fprintf(f, "Render Time:\n");
    times(f, "Parse Time:", parse_s);
    times(f, "Build Time:", build_s);
    times(f, "Trace Time:", st->trace_seconds);
    fprintf(f, "              using %d thread(s) with %.3f CPU-seconds total\n", st->threads,
            st->cpu_seconds);
    fprintf(f, "  %-16s %.0f rays/s\n", "Speed:", per(rays, 1) / (st->trace_seconds > 0 ?
            st->trace_seconds : 1.0));
}
