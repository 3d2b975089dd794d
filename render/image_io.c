/* image_io.c - the end of the pipeline: linear colours encoded as POV-Ray 3.7 encodes them
 * (reference §4.2), the auxiliary layers (depth, normals, object ids) made visible, and
 * images written as 8-bit PNG (libpng) or binary PPM through a temporary file that is
 * renamed into place only when complete. */
#include "render_int.h"

#include <errno.h>
#include <png.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

/* POV-Ray's sRGB encode is single precision (float constants, float power): a double encode
 * lands one step off at some rounding boundaries.  Clipping comes after the encode. */
static uint8_t encode_formula(float x)
{
    float e = x <= 0.0031308f ? 12.92f * x : 1.055f * powf(x, 1.0f / 2.4f) - 0.055f;
    if (!(e > 0.0f))
        e = 0.0f;  /* also NaN */
    if (e > 1.0f)
        e = 1.0f;
    return (uint8_t)floorf(e * 255.0f + 0.5f);
}

/* The same encode without a power per channel (three per pixel were a third of writing a
 * PNG): the formula never decreases as x grows, so it is the number of steps whose least
 * input x passes.  enc_lim[k] is the bit pattern of the least positive float encoding to k
 * or more (positive floats order as their bit patterns), found by bisection on the formula
 * itself; enc_base holds the code at the start of each 2^16-float bucket, from which at most
 * a step or two remain.  tests/unit/test_render.c checks every float of the curve's power
 * segment, and a sample of the rest, against the formula. */
enum { ENC_SHIFT = 16, ENC_ONE = 0x3f800000 /* 1.0f */ };
static uint32_t enc_lim[257];
static uint8_t enc_base[(ENC_ONE >> ENC_SHIFT) + 1];
static pthread_once_t enc_once = PTHREAD_ONCE_INIT;

static float float_of(uint32_t b)
{
    float x;
    memcpy(&x, &b, sizeof x);
    return x;
}

static void enc_init(void)
{
    for (unsigned k = 1; k < 256; k++) {
        uint32_t lo = 0, hi = ENC_ONE;  /* encode(1.0f) = 255 >= k */
        while (lo < hi) {
            uint32_t mid = lo + (hi - lo) / 2;
            if (encode_formula(float_of(mid)) >= k)
                hi = mid;
            else
                lo = mid + 1;
        }
        enc_lim[k] = lo;
    }
    enc_lim[256] = UINT32_MAX;
    for (uint32_t i = 0; i <= ENC_ONE >> ENC_SHIFT; i++)
        enc_base[i] = encode_formula(float_of(i << ENC_SHIFT));
}

/* render_encode_srgb once the tables are made. */
static inline uint8_t encode_table(double v)
{
    float x = (float)v;
    if (!(x > 0.0f))
        return 0;  /* also NaN and -0 */
    uint32_t b;
    memcpy(&b, &x, sizeof b);
    if (b >= enc_lim[255])
        return 255;  /* also above 1 and infinite */
    unsigned k = enc_base[b >> ENC_SHIFT];
    while (b >= enc_lim[k + 1])
        k++;
    return (uint8_t)k;
}

uint8_t render_encode_srgb(double v)
{
    pthread_once(&enc_once, enc_init);
    return encode_table(v);
}

/* ---- layers as 8-bit rows -------------------------------------------------------------- */

typedef struct Rows {
    const RenderImage *img;
    RenderLayer layer;
    float dmin, dmax;   /* finite depth range, for the depth layer */
    const unsigned char *raw;  /* instead of img: ready 8-bit rows */
    int width, height;
} Rows;

/* A distinct, stable colour per object id (a hash; never black, which marks misses). */
static void id_color(uint32_t id, uint8_t out[3])
{
    uint32_t h = id * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    for (int k = 0; k < 3; k++)
        out[k] = (uint8_t)(64 + ((h >> (8 * k)) & 0xff) % 192);
}

static void row_of(const Rows *r, int y, uint8_t *out)
{
    if (r->raw) {
        memcpy(out, r->raw + 3 * (size_t)y * (size_t)r->width, 3 * (size_t)r->width);
        return;
    }
    const RenderImage *img = r->img;
    size_t base = (size_t)y * (size_t)img->width;
    pthread_once(&enc_once, enc_init);
    for (int x = 0; x < img->width; x++) {
        size_t at = base + (size_t)x;
        uint8_t *o = out + 3 * (size_t)x;
        switch (r->layer) {
        case RENDER_LAYER_COLOR:
            for (int k = 0; k < 3; k++)
                o[k] = encode_table((double)img->rgb[3 * at + k]);
            break;
        case RENDER_LAYER_DEPTH: {
            double dv = (double)img->depth[at], lo = (double)r->dmin, hi = (double)r->dmax;
            double g = 0.0;  /* near white (255), far dark grey (55), misses black */
            if (isfinite(dv))
                g = hi > lo ? 255.0 - 200.0 * (dv - lo) / (hi - lo) : 255.0;
            o[0] = o[1] = o[2] = (uint8_t)(g + 0.5);
            break;
        }
        case RENDER_LAYER_NORMAL: {
            const float *n = img->normal + 3 * at;
            bool miss = n[0] == 0.0f && n[1] == 0.0f && n[2] == 0.0f;
            for (int k = 0; k < 3; k++)
                o[k] = miss ? 0 : (uint8_t)((n[k] + 1.0f) * 127.5f + 0.5f);
            break;
        }
        case RENDER_LAYER_ID:
            if (img->id[at])
                id_color(img->id[at], o);
            else
                o[0] = o[1] = o[2] = 0;
            break;
        }
    }
}

/* ---- file formats ------------------------------------------------------------------------ */

static int put_ppm(FILE *f, const Rows *r, uint8_t *row)
{
    if (fprintf(f, "P6\n%d %d\n255\n", r->width, r->height) < 0)
        return -1;
    for (int y = 0; y < r->height; y++) {
        row_of(r, y, row);
        if (fwrite(row, 3, (size_t)r->width, f) != (size_t)r->width)
            return -1;
    }
    return 0;
}

static void png_fail(png_structp png, png_const_charp msg)
{
    (void)msg;
    png_longjmp(png, 1);
}

static void png_warn(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* 8-bit RGB with the sRGB and gAMA chunks POV-Ray writes; libpng reports errors by longjmp,
 * so nothing that changes after setjmp lives in this frame. */
static int put_png(FILE *f, const Rows *r, uint8_t *row)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, png_fail, png_warn);
    if (!png)
        return -1;
    png_infop info = png_create_info_struct(png);
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, f);
    png_set_IHDR(png, info, (png_uint_32)r->width, (png_uint_32)r->height, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    if (r->layer == RENDER_LAYER_COLOR) {
        png_set_gAMA_fixed(png, info, 45455);
        png_set_sRGB(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    }
    /* one filter for every row: libpng's choice among all five per row was a third of
     * writing the file, and Sub alone compresses rendered images as well or better (the
     * renderer benchmark's scenes: 5% smaller) */
    png_set_filter(png, 0, PNG_FILTER_SUB);
    png_write_info(png, info);
    for (int y = 0; y < r->height; y++) {
        row_of(r, y, row);
        png_write_row(png, row);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return 0;
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcasecmp(s + a - b, suffix) == 0;
}

/* 0: PNG, 1: PPM, -1: unknown (by the name's ending, in any case, as OpenSCAD takes it:
 * `-o out.PNG` writes a PNG). */
static int format_of(const char *path)
{
    return ends_with(path, ".png") ? 0 : ends_with(path, ".ppm") ? 1 : -1;
}

/* The temporary name beside path: path + ".tmpXXXXXX" for mkstemp; NULL when out of memory. */
static char *temp_name(const char *path)
{
    size_t n = strlen(path) + 12;
    char *t = malloc(n);
    if (t)
        snprintf(t, n, "%s.tmpXXXXXX", path);
    return t;
}

int render_output_check(const char *path, RenderDiag *d)
{
    if (format_of(path) < 0)
        return rdiag_error(d, RENDER_EX_USAGE, "cannot tell the image format of '%s' (use "
                           ".png or .ppm)", path);
    char *tmp = temp_name(path);
    if (!tmp)
        return rdiag_error(d, RENDER_EX_INTERNAL, "out of memory");
    int fd = mkstemp(tmp);
    if (fd < 0) {
        int e = errno;
        free(tmp);
        return rdiag_error(d, RENDER_EX_IO, "cannot write '%s': %s", path, strerror(e));
    }
    close(fd);
    remove(tmp);
    free(tmp);
    return RENDER_OK;
}

static int layer_check(const RenderImage *img, RenderLayer layer, RenderDiag *d)
{
    bool have = layer == RENDER_LAYER_COLOR ? img->rgb != NULL
                : layer == RENDER_LAYER_DEPTH ? img->depth != NULL
                : layer == RENDER_LAYER_NORMAL ? img->normal != NULL : img->id != NULL;
    if (!have)
        return rdiag_error(d, RENDER_EX_USAGE, "that image layer was not rendered");
    return RENDER_OK;
}

static void depth_range(const RenderImage *img, Rows *r)
{
    r->dmin = INFINITY;
    r->dmax = -INFINITY;
    if (r->layer != RENDER_LAYER_DEPTH)
        return;
    size_t n = (size_t)img->width * (size_t)img->height;
    for (size_t i = 0; i < n; i++)
        if (isfinite(img->depth[i])) {
            if (img->depth[i] < r->dmin) r->dmin = img->depth[i];
            if (img->depth[i] > r->dmax) r->dmax = img->depth[i];
        }
}

/* Writes the image to the open temporary file fd (closed here); 0, or -1 with errno. */
static int write_file(int fd, const Rows *r, int fmt, uint8_t *row)
{
    FILE *f = fdopen(fd, "wb");
    if (!f) {
        close(fd);
        return -1;
    }
    errno = 0;
    int rc = fmt == 0 ? put_png(f, r, row) : put_ppm(f, r, row);
    int e = errno;
    if (rc == 0 && (fflush(f) != 0 || fsync(fileno(f)) != 0)) {
        rc = -1;
        e = errno;
    }
    if (fclose(f) != 0 && rc == 0) {
        rc = -1;
        e = errno;
    }
    errno = e;
    return rc;
}

/* Writes the rows of r to path (format fmt) through a temporary file renamed into place. */
static int write_rows(const Rows *r, int fmt, const char *path, CsgMem *mem, RenderDiag *d)
{
    uint8_t *row = csg_mem_realloc(mem, NULL, 0, 3 * (size_t)r->width);
    char *tmp = temp_name(path);
    if (!row || !tmp) {
        csg_mem_free(mem, row, 3 * (size_t)r->width);
        free(tmp);
        return rdiag_error(d, RENDER_EX_INTERNAL, "out of memory writing '%s'", path);
    }
    int fd = mkstemp(tmp);
    int e = errno;
    int rc = fd < 0 ? -1 : write_file(fd, r, fmt, row);
    if (fd >= 0)
        e = errno;
    /* mkstemp makes the file 0600; an image is as readable as any file the user writes */
    if (rc == 0) {
        mode_t um = umask(0);
        umask(um);
        if (chmod(tmp, 0666 & ~um) != 0 || rename(tmp, path) != 0) {
            rc = -1;
            e = errno;
        }
    }
    if (rc != 0 && fd >= 0)
        remove(tmp);
    free(tmp);
    csg_mem_free(mem, row, 3 * (size_t)r->width);
    if (rc != 0)
        return rdiag_error(d, RENDER_EX_IO, "cannot write '%s': %s", path,
                           strerror(e ? e : EIO));
    return RENDER_OK;
}

int render_image_write(const RenderImage *img, RenderLayer layer, const char *path,
                       RenderDiag *d)
{
    int fmt = format_of(path);
    if (fmt < 0)
        return rdiag_error(d, RENDER_EX_USAGE, "cannot tell the image format of '%s' (use "
                           ".png or .ppm)", path);
    int rc = layer_check(img, layer, d);
    if (rc)
        return rc;
    Rows r = {img, layer, 0, 0, NULL, img->width, img->height};
    depth_range(img, &r);
    return write_rows(&r, fmt, path, img->mem, d);
}

int render_png_write_rgb8(const char *path, const unsigned char *rgb, int width, int height,
                          RenderDiag *d)
{
    Rows r = {NULL, RENDER_LAYER_ID, 0, 0, rgb, width, height};  /* no colour chunks */
    return write_rows(&r, 0, path, NULL, d);
}

/* ---- reading ----------------------------------------------------------------------------- */

typedef struct PngIn {
    png_structp png;
    png_infop info;
    unsigned char *pix;
    png_bytep *rows;
} PngIn;

/* Decodes the open file f into in->pix; libpng's errors longjmp back here, so everything
 * that must be freed lives in *in, not in this frame.  0, or -1 on a bad file. */
static int png_decode(FILE *f, PngIn *in, int *width, int *height)
{
    if (setjmp(png_jmpbuf(in->png)))
        return -1;
    png_init_io(in->png, f);
    png_read_info(in->png, in->info);
    png_uint_32 w = png_get_image_width(in->png, in->info);
    png_uint_32 h = png_get_image_height(in->png, in->info);
    if (w < 1 || h < 1 || w > RENDER_MAX_SIDE || h > RENDER_MAX_SIDE)
        return -1;
    png_set_expand(in->png);          /* palette, low-bit grey, tRNS: to 8-bit channels */
    png_set_strip_16(in->png);
    png_set_strip_alpha(in->png);
    png_set_gray_to_rgb(in->png);
    png_read_update_info(in->png, in->info);
    if (png_get_rowbytes(in->png, in->info) != 3 * (size_t)w)
        return -1;
    in->pix = malloc(3 * (size_t)w * (size_t)h);
    in->rows = malloc((size_t)h * sizeof *in->rows);
    if (!in->pix || !in->rows)
        return -1;
    for (png_uint_32 y = 0; y < h; y++)
        in->rows[y] = in->pix + 3 * (size_t)w * y;
    png_read_image(in->png, in->rows);
    *width = (int)w;
    *height = (int)h;
    return 0;
}

int render_png_read(const char *path, unsigned char **out, int *width, int *height,
                    RenderDiag *d)
{
    *out = NULL;
    FILE *f = fopen(path, "rb");
    if (!f)
        return rdiag_error(d, RENDER_EX_IO, "cannot read '%s': %s", path, strerror(errno));
    PngIn in = {NULL, NULL, NULL, NULL};
    in.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, png_fail, png_warn);
    if (in.png)
        in.info = png_create_info_struct(in.png);
    int rc = in.info ? png_decode(f, &in, width, height) : -1;
    png_destroy_read_struct(in.png ? &in.png : NULL, in.info ? &in.info : NULL, NULL);
    fclose(f);
    free(in.rows);
    if (rc != 0) {
        free(in.pix);
        return rdiag_error(d, RENDER_EX_IO, "cannot read '%s': not a readable PNG image",
                           path);
    }
    *out = in.pix;
    return RENDER_OK;
}
