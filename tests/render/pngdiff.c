/* pngdiff.c - compares the pixels of two PNG files (chunks such as tIME are ignored), for the
 * image tests of tests/render/: qcsg's render against POV-Ray's.  Prints a summary and the
 * first differing pixels.  Exit status: 0 identical, 1 different, 2 unreadable.
 * usage: pngdiff [-q] [--tolerance N] A.png B.png */
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct Img {
    png_uint_32 w, h;
    unsigned char *rgb;  /* 3 bytes per pixel, rows top to bottom */
} Img;

/* Reads any PNG as 8-bit RGB (palette expanded, 16-bit stripped, alpha and grey converted). */
static int load(const char *path, Img *img)
{
    png_image pi;
    memset(&pi, 0, sizeof pi);
    pi.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&pi, path)) {
        fprintf(stderr, "pngdiff: %s: %s\n", path, pi.message);
        return -1;
    }
    pi.format = PNG_FORMAT_RGB;
    img->w = pi.width;
    img->h = pi.height;
    img->rgb = malloc(PNG_IMAGE_SIZE(pi));
    if (!img->rgb || !png_image_finish_read(&pi, NULL, img->rgb, 0, NULL)) {
        fprintf(stderr, "pngdiff: %s: %s\n", path, img->rgb ? pi.message : "out of memory");
        png_image_free(&pi);
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    int quiet = 0, tol = 0, i = 1;
    for (; i < argc && argv[i][0] == '-'; i++) {
        if (!strcmp(argv[i], "-q"))
            quiet = 1;
        else if (!strcmp(argv[i], "--tolerance") && i + 1 < argc)
            tol = atoi(argv[++i]);
        else
            break;
    }
    if (argc - i != 2) {
        fprintf(stderr, "usage: pngdiff [-q] [--tolerance N] A.png B.png\n");
        return 2;
    }
    Img a = {0}, b = {0};
    if (load(argv[i], &a) || load(argv[i + 1], &b))
        return 2;
    if (a.w != b.w || a.h != b.h) {
        printf("sizes differ: %ux%u vs %ux%u\n", a.w, a.h, b.w, b.h);
        return 1;
    }
    size_t n = (size_t)a.w * a.h, bad = 0;
    int worst = 0;
    for (size_t p = 0; p < n; p++) {
        int d = 0;
        for (int k = 0; k < 3; k++) {
            int e = abs(a.rgb[3 * p + k] - b.rgb[3 * p + k]);
            d = e > d ? e : d;
        }
        worst = d > worst ? d : worst;
        if (d > tol) {
            if (bad < 8 && !quiet)
                printf("  (%zu,%zu): (%d,%d,%d) vs (%d,%d,%d)\n", p % a.w, p / a.w,
                       a.rgb[3 * p], a.rgb[3 * p + 1], a.rgb[3 * p + 2], b.rgb[3 * p],
                       b.rgb[3 * p + 1], b.rgb[3 * p + 2]);
            bad++;
        }
    }
    if (!quiet || bad)
        printf("%zu of %zu pixels differ (largest channel difference %d)\n", bad, n, worst);
    free(a.rgb);
    free(b.rgb);
    return bad ? 1 : 0;
}
