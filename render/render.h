/* render.h - the public face of the renderer: POV-Ray 3.7.0.10's shading model over the
 * kernel's exact CSG solids, cameras with POV-Ray's and OpenSCAD's semantics, anti-aliasing,
 * threads, and images written as POV-Ray writes them (PNG through libpng, PPM).
 *
 * render/ sees only csg.h.  It never prints: messages go to a RenderDiag sink, statistics
 * to a FILE the driver hands over.  Every function is reentrant; nothing here is global.
 */
#ifndef QCSG_RENDER_H
#define QCSG_RENDER_H

#include "csg.h"

#include <stdio.h>

/* ---- Diagnostics ----------------------------------------------------------------------- */

/* Exit statuses, the same sysexits values as the rest of qcsg. */
enum { RENDER_OK = 0, RENDER_EX_USAGE = 64, RENDER_EX_SCENE = 65, RENDER_EX_INTERNAL = 70,
       RENDER_EX_IO = 74 };

typedef enum RenderLevel { RENDER_NOTE, RENDER_WARNING, RENDER_ERROR } RenderLevel;

/* text is valid only during the call; it has no level prefix and no trailing newline.
 * where is the place in the script of what the message is about (a solid, a colour, a
 * light), or has no file for a message about the whole scene or the options. */
typedef void (*RenderMessageFn)(void *ctx, RenderLevel level, CsgPlace where,
                                const char *text);

/* Where the renderer's messages go.  fn may be NULL (messages are only counted). */
typedef struct RenderDiag {
    RenderMessageFn fn;
    void *ctx;
    int errors, warnings;
} RenderDiag;

/* ---- Cameras --------------------------------------------------------------------------- */

/* A camera as POV-Ray holds it after parsing: the image spans one `right` across and one
 * `up` down, whatever its pixel size (reference §2).  World units, any handedness: `right`
 * is the true screen-right direction. */
typedef struct RenderCamera {
    bool orthographic;
    double location[3], direction[3], up[3], right[3];
} RenderCamera;

/* The items of a POV-Ray camera { } block; has_* false means "not written".  Processed in
 * POV-Ray's fixed order (reference §2.2): vectors, angle, look_at, orthographic sizing. */
typedef struct RenderPovCamera {
    bool orthographic;
    bool has_location, has_direction, has_up, has_right, has_sky, has_look_at, has_angle;
    double location[3], direction[3], up[3], right[3], sky[3], look_at[3];
    double angle;          /* horizontal field of view, degrees, 0 < angle < 180 */
} RenderPovCamera;

/* Fills out from a POV-Ray camera block.  Returns RENDER_OK, or RENDER_EX_SCENE with an error
 * in d for a camera POV-Ray rejects (look_at at the location, a bad angle); warns where
 * POV-Ray warns (sky along the view). */
int render_camera_pov(const RenderPovCamera *c, RenderCamera *out, RenderDiag *d);

/* A camera at eye looking at target with sky as screen up (qcsg's camera(), OpenSCAD's
 * --camera=eye,center): vfov is the vertical field of view in degrees; an orthographic
 * camera shows ortho_height world units top to bottom.  aspect = width/height.  Returns
 * RENDER_OK, or RENDER_EX_SCENE with an error in d for degenerate vectors or angles. */
int render_camera_look(const double eye[3], const double target[3], const double sky[3],
                       double vfov, bool orthographic, double ortho_height, double aspect,
                       RenderCamera *out, RenderDiag *d);

/* OpenSCAD's camera options (--camera, --viewall, --autocenter, --projection). */
typedef enum RenderViewKind {
    RENDER_VIEW_SCENE,   /* the scene's camera(), else OpenSCAD's default view */
    RENDER_VIEW_GIMBAL,  /* v = translate x,y,z, rotate x,y,z (degrees), distance */
    RENDER_VIEW_VECTOR   /* v = eye x,y,z, centre x,y,z */
} RenderViewKind;
typedef struct RenderView {
    RenderViewKind kind;
    double v[7];
    int viewall, autocenter;  /* -1: the kind's default (on only for the default view) */
    int projection;           /* -1: the scene's or perspective; 0 perspective; 1 ortho */
} RenderView;

/* A view with nothing given: the scene's camera or OpenSCAD's default view. */
void render_view_init(RenderView *v);

/* The camera for a width x height image of the scene under the view options, as OpenSCAD
 * frames it (default rotation [55,0,25], vertical fov 22.5 degrees, viewall and autocenter
 * from the world's bounds).  Returns RENDER_OK or RENDER_EX_SCENE (degenerate camera, error
 * in d).  w may be NULL (no bounds: the origin is framed as an empty scene). */
int render_camera_resolve(const CsgScene *s, const CsgWorld *w, const RenderView *v, int width,
                          int height, RenderCamera *out, RenderDiag *d);

/* The ray through image position (x0, y0), x0 = (i+0.5)/W - 0.5 and y0 = 0.5 - (j+0.5)/H for
 * pixel (i, j); the direction is unit length. */
void render_camera_ray(const RenderCamera *c, double x0, double y0, CsgRay *out);

/* ---- Scheme: what a scene leaves unset ---------------------------------------------------- */

/* OpenSCAD's Cornfield colours, linear (decoded from their sRGB bytes, so they come out as
 * the same bytes): faces #f9d72c, cut faces of subtracted parts #9dcb51, background #ffffe5. */
void render_scheme_colors(double face[3], double cut[3], double background[3]);

/* The light set used when a scene has none: returns how many were written to out
 * (RENDER_DEFAULT_LIGHTS), lights fixed to the camera as OpenSCAD's preview lights are. */
enum { RENDER_DEFAULT_LIGHTS = 2 };
size_t render_default_lights(const RenderCamera *c, CsgLight out[RENDER_DEFAULT_LIGHTS]);
/* How many lights a render of s uses: its own, or the default pair. */
size_t render_light_count(const CsgScene *s);

/* The finish of surfaces in a scene without lights (OpenSCAD's look): its terms with their
 * CSG_MAT_* bits set.  In scenes with lights, unset terms take POV-Ray's defaults. */
void render_scheme_finish(CsgMaterial *out);

/* ---- Rendering ----------------------------------------------------------------------------- */

typedef enum RenderAA {
    RENDER_AA_OFF,       /* one ray through each pixel centre, as POV-Ray's -A */
    RENDER_AA_GRID,      /* aa_n x aa_n jittered samples in every pixel */
    RENDER_AA_ADAPTIVE   /* the centre ray; aa_n x aa_n more where neighbours differ */
} RenderAA;

typedef struct RenderProgress {
    uint64_t done, total;  /* pixels (each pass counts once per pixel) */
    uint64_t rays;         /* every ray traced so far: camera, shadow, reflected */
    double seconds;        /* since the start of tracing */
} RenderProgress;
/* Called from the rendering thread about every 100 ms and once at the end. */
typedef void (*RenderProgressFn)(void *ctx, const RenderProgress *p);

typedef struct RenderOptions {
    int width, height;           /* pixels, 1 .. RENDER_MAX_SIDE each */
    int threads;                 /* 0: every online core */
    RenderAA aa;
    int aa_n;                    /* samples per side, 2 .. 16 */
    double aa_threshold;         /* adaptive: summed |difference| of encoded channels */
    int max_trace_level;         /* POV-Ray's max_trace_level, 1 .. 256 */
    double adc_bailout;          /* rays of smaller weight return black */
    bool depth, normals, ids;    /* also fill the auxiliary images */
    RenderProgressFn progress;   /* may be NULL */
    void *progress_ctx;
    CsgMem *mem;                 /* charged for images and scratch; may be NULL */
} RenderOptions;

enum { RENDER_MAX_SIDE = 32768 };                        /* pixels per side */
#define RENDER_MAX_PIXELS ((uint64_t)1 << 28)           /* pixels per image */

/* Options as POV-Ray's defaults with -A: 800x600, no anti-aliasing, trace level 5, adc
 * bailout 1/255, every core. */
void render_options_init(RenderOptions *o);

/* An image: linear colour per pixel (row 0 at the top), and what was asked for of the first
 * surface each pixel centre sees.  Owns its buffers (render_image_fini frees them). */
typedef struct RenderImage {
    int width, height;
    float *rgb;          /* 3 per pixel, linear colour in single precision, as POV-Ray's */
    float *depth;        /* distance along the unit camera ray; INFINITY on a miss */
    float *normal;       /* 3 per pixel, world space, facing the camera; 0 on a miss */
    uint32_t *id;        /* csg_end_object of the surface; 0 on a miss */
    CsgMem *mem;
} RenderImage;

void render_image_fini(RenderImage *img);

/* Statistics in POV-Ray's manner, summed over threads. */
typedef struct RenderStats {
    int width, height, threads;
    uint64_t pixels, samples;
    uint64_t camera_rays, reflected_rays, shadow_rays, shadow_blocked;
    CsgStats kernel;     /* box tests, primitive tests, CSG evaluations, kernel queries */
    double trace_seconds, cpu_seconds;
} RenderStats;

/* Renders scene s (compiled as w) through camera c.  Returns RENDER_OK with out filled (the
 * caller finishes it with render_image_fini), RENDER_EX_USAGE for bad options,
 * RENDER_EX_INTERNAL when out of memory; out is then empty.  Warnings (a camera or light
 * inside a solid, no solids) go to d.  The image is the same for any thread count.  stats may
 * be NULL. */
int render_image(const CsgScene *s, const CsgWorld *w, const RenderCamera *c,
                 const RenderOptions *o, RenderImage *out, RenderStats *stats, RenderDiag *d);

/* Checks options alone (sizes, counts): RENDER_OK or RENDER_EX_USAGE with an error in d. */
int render_options_check(const RenderOptions *o, RenderDiag *d);

/* Writes POV-Ray-style statistics; parse and build are the driver's times in seconds. */
void render_stats_print(const RenderStats *st, double parse_s, double build_s, FILE *f);

/* ---- Output -------------------------------------------------------------------------------- */

/* One channel as POV-Ray 3.7 writes it to an 8-bit file: single-precision sRGB encode, clip
 * to [0,1], floor(e*255 + 0.5). */
uint8_t render_encode_srgb(double v);

typedef enum RenderLayer {
    RENDER_LAYER_COLOR,   /* the picture */
    RENDER_LAYER_DEPTH,   /* grey, near white to far dark; misses black */
    RENDER_LAYER_NORMAL,  /* rgb = (n + 1)/2 */
    RENDER_LAYER_ID       /* a distinct colour per object; misses black */
} RenderLayer;

/* Writes one layer of img to path, PNG (8-bit RGB through libpng) or binary PPM by the name's
 * ending (.png, .ppm), through a temporary file in the same folder renamed into place when
 * complete: no partial file is ever left.  Returns RENDER_OK, RENDER_EX_USAGE (unknown
 * ending, a layer not rendered) or RENDER_EX_IO, with the error in d. */
int render_image_write(const RenderImage *img, RenderLayer layer, const char *path,
                       RenderDiag *d);

/* Checks before rendering that path can be written (its folder exists and takes a new
 * file; its ending is known): RENDER_OK, or RENDER_EX_USAGE / RENDER_EX_IO with the error. */
int render_output_check(const char *path, RenderDiag *d);

/* Reads an 8-bit picture (PNG of any colour type and depth, converted to 8-bit RGB) into
 * *out: width*height*3 bytes, row 0 at the top, allocated with malloc (the caller frees it).
 * Returns RENDER_OK, or RENDER_EX_IO (unreadable, not a PNG) with the error in d. */
int render_png_read(const char *path, unsigned char **out, int *width, int *height,
                    RenderDiag *d);

/* Writes 8-bit RGB pixels (3 per pixel, row 0 at the top) as a PNG, atomically as
 * render_image_write: RENDER_OK, RENDER_EX_IO or RENDER_EX_INTERNAL with the error in d. */
int render_png_write_rgb8(const char *path, const unsigned char *rgb, int width, int height,
                          RenderDiag *d);

/* ---- POV-Ray export (pov_export.c) ------------------------------------------------------- */

typedef struct RenderPovOptions {
    int width, height;       /* the image the camera was resolved for (named in a comment) */
    int max_trace_level;     /* written to global_settings */
    bool mask;               /* a silhouette: solids flat white, background black, no lights */
    const char *source;      /* the script's name for the header comment, or NULL */
    const CsgWorld *world;   /* for the camera-inside-a-solid warning; may be NULL */
    CsgMem *mem;             /* charged for the export's tables; may be NULL */
} RenderPovOptions;

/* 800x600, trace level 5, not a mask. */
void render_pov_options_init(RenderPovOptions *o);

/* Writes scene s, seen through camera c (render_camera_resolve's), as POV-Ray 3.7 SDL that
 * renders the picture render_image() renders: the renderer's lights, colours and finishes
 * written out, qcsg's coordinates unchanged (docs/pov.md).  Constructs POV-Ray cannot
 * represent exactly get a warning in d.  Returns RENDER_OK, RENDER_EX_SCENE (camera vectors
 * not finite), RENDER_EX_INTERNAL (out of memory) or RENDER_EX_IO (a write failed). */
int render_pov_write(const CsgScene *s, const RenderCamera *c, const RenderPovOptions *o,
                     FILE *f, RenderDiag *d);

/* The same to path ("-": standard output) through a temporary file renamed into place when
 * complete: no partial file is ever left. */
int render_pov_export(const CsgScene *s, const RenderCamera *c, const RenderPovOptions *o,
                      const char *path, RenderDiag *d);

#endif
