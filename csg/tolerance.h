/* tolerance.h - every tolerance of the geometry kernel, with its unit and what breaks if it
 * changes.  No other file writes an inline epsilon. */
#ifndef QCSG_TOLERANCE_H
#define QCSG_TOLERANCE_H

/* A quadric's leading coefficient a = d'Ad below this fraction of |A| |d|^2 (unitless) is
 * treated as zero: the ray runs parallel to an axis of a cylinder, cone or paraboloid and the
 * equation is linear.  Larger values misclassify grazing rays; smaller ones let rounding flip
 * the sign of a and turn "inside between the roots" into "inside outside them". */
#define CSG_EPS_LINEAR 1e-12

/* A ray whose direction makes n.d smaller than this fraction of |n| |d| (unitless) is
 * parallel to a plane: it is wholly inside or wholly outside the half-space. */
#define CSG_EPS_PARALLEL 1e-15

/* Intervals shorter than this fraction of max(1, |t|) (unitless) are dropped after every
 * boolean.  This is the coincident-face rule: flush faces of a difference meet at t values
 * that differ only by rounding, and the sliver between them would show as speckles. */
#define CSG_EPS_SLIVER 1e-9

/* A linear map L is a similarity (rotation and uniform scale, perhaps a mirror) when L L^T
 * is s^2 I to this fraction of s^2 (unitless): a sphere under it is kept as a sphere (centre
 * and radius), which is faster to intersect.  The cost of a false positive is a sphere off
 * by this relative amount from the ellipsoid written; rotations by angles whose sines and
 * cosines are rounded pass at about 1e-16. */
#define CSG_EPS_SIMILAR 1e-12

/* Parameters t beyond this magnitude (world units along a unit ray) are infinite: the far
 * root of a nearly linear quadric. */
#define CSG_T_HUGE 1e30

/* Infinity as a double (math.h gives a float, which -Wdouble-promotion rejects). */
#define CSG_INF ((double)INFINITY)

#endif
