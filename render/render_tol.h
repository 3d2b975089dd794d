/* render_tol.h - every tolerance and constant of the renderer, with its unit, where it comes
 * from, and what breaks if it changes.  No other file in render/ writes an inline epsilon.
 * POV-Ray's values are reference §9 and §15 (POV-Ray 3.7.0.10); OpenSCAD's are §18. */
#ifndef QCSG_RENDER_TOL_H
#define QCSG_RENDER_TOL_H

/* ---- POV-Ray's tracing tolerances --------------------------------------------------------- */

/* The nearest accepted hit of any ray, world units along the unit ray (MIN_ISECT_DEPTH).  A
 * reflected or shadow ray starts on the surface with no offset: this keeps it from hitting
 * that surface again.  Smaller lets rounding re-hit (black speckles); larger misses thin
 * gaps, and either breaks bit-identity with POV-Ray. */
#define RENDER_HIT_MIN 1e-4

/* Shadow rays ignore blockers closer than this to the lit point or to the light (world
 * units): a point on a surface never shadows itself. */
#define RENDER_SHADOW_EPS 1e-3

/* Hits at this distance or farther are no hits (MAX_DISTANCE, world units): the ray sees the
 * background, as a distant plane's horizon does in POV-Ray.  Also the shadow-ray length of a
 * directional light, which has no position. */
#define RENDER_MAX_DIST 1e7

/* A light whose attenuated colour is below this in every channel is skipped; a light with
 * N.L below this (N facing the viewer) is skipped entirely: no diffuse, highlight or shadow
 * ray.  Unitless.  Changing it changes which grazing pixels get light. */
#define RENDER_LIGHT_EPS 1e-10

/* Fading applies only when |fade_distance| passes this (world units). */
#define RENDER_FADE_EPS 1e-10

/* POV-Ray's speed cut of the phong term: with phong_size >= RENDER_PHONG_CUT_SIZE the term is
 * dropped where R.L <= RENDER_PHONG_CUT_COS.  Kept because POV-Ray's images depend on it. */
#define RENDER_PHONG_CUT_SIZE 60.0
#define RENDER_PHONG_CUT_COS 0.0008

/* The metallic tint's Fresnel approximation F = A/(x - B)^2 - C, clamped to [0,1], with x the
 * light's angle from the normal over pi/2 (POV-Ray's empirical constants). */
#define RENDER_FRESNEL_A 0.014567225
#define RENDER_FRESNEL_B 1.12
#define RENDER_FRESNEL_C 0.011612903

/* POV-Ray's globals: max_trace_level (the parser clamps it to 1..256) and adc_bailout. */
#define RENDER_TRACE_LEVEL_DEFAULT 5
#define RENDER_TRACE_LEVEL_MAX 256
#define RENDER_ADC_BAILOUT (1.0 / 255.0)

/* POV-Ray's finish defaults (Create_Finish); a finish is stored in single precision, so every
 * term passes through float before use (reference §5). */
#define RENDER_DEF_AMBIENT 0.1
#define RENDER_DEF_DIFFUSE 0.6
#define RENDER_DEF_BRILLIANCE 1.0
#define RENDER_DEF_PHONG_SIZE 40.0
#define RENDER_DEF_ROUGHNESS 0.05

/* The default camera of a POV-Ray camera block: right is exactly 1.33, not 4/3. */
#define RENDER_POV_RIGHT 1.33

/* Vectors shorter than this (world units) are degenerate: a camera's eye at its target, a
 * sky along the view.  POV-Ray's own test of sky x direction uses the same size. */
#define RENDER_VEC_EPS 1e-10

/* ---- OpenSCAD's view (reference §18) ------------------------------------------------------ */

#define RENDER_OSCAD_FOV 22.5          /* vertical field of view, degrees */
#define RENDER_OSCAD_RX 55.0           /* the default $vpr, degrees */
#define RENDER_OSCAD_RY 0.0
#define RENDER_OSCAD_RZ 25.0
#define RENDER_OSCAD_EMPTY_DIST 140.0  /* camera distance for an empty scene, world units */

/* ---- qcsg's own choices -------------------------------------------------------------------- */

/* The scheme finish of scenes without lights, fitted so that the default cube's three visible
 * faces come out within a few levels of OpenSCAD's preview, which shades base*(0.2+|n.l|) in
 * display space: in linear space that curve is near a power law, hence the brilliance. */
#define RENDER_SCHEME_AMBIENT 0.03
#define RENDER_SCHEME_DIFFUSE 1.43
#define RENDER_SCHEME_BRILLIANCE 1.725

/* Tiles handed to threads are this many pixels square: small enough to balance two cores on
 * a 64x48 test image, large enough that the atomic counter is never contended. */
#define RENDER_TILE 16

/* Each render thread's stack (MiB): the kernel evaluates CSG trees recursively, and a
 * scene's tree may nest CSG_MAX_DEPTH levels (docs/language.md, "Limits"). */
#define RENDER_STACK_MIB 256

/* The progress callback is called at most this often (seconds). */
#define RENDER_PROGRESS_PERIOD 0.1

/* Anti-aliasing: the default samples per side and the adaptive threshold (sum over channels
 * of |difference| of the encoded 0..1 values between a pixel and a neighbour). */
#define RENDER_AA_N_DEFAULT 3
#define RENDER_AA_N_MAX 16
#define RENDER_AA_THRESHOLD_DEFAULT 0.1

#endif
