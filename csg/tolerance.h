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

/* A rounded 2x2 determinant a b - c d larger than this fraction of |a b| + |c d| has the
 * sign of the exact one (the rounding of the two products and the difference is below
 * 3 * 2^-53 of that sum); smaller ones are recomputed with fused multiply-adds.  Smaller
 * values would trust signs that rounding can flip, and let a ray slip between triangles. */
#define CSG_EPS_DOP 4e-16

/* A mesh's triangle boxes grow by this fraction of the mesh's largest coordinate (at least
 * 1 world unit's worth): the slab test rounds, and a ray through a corner shared by flat
 * boxes can otherwise miss all of them and slip through the mesh.  Larger values only cost
 * box tests. */
#define CSG_EPS_BOX_PAD 1e-9

/* Box faces whose slab times along a ray lie within this of each other meet at an edge the
 * ray passes: which face it enters (or leaves) by is then POV-Ray's choice, the one whose
 * axis the ray runs more along, and the time stays the first axis's (POV-Ray 3.7's box,
 * CLOSE_TOLERANCE), so edge pixels shade as POV-Ray shades them.  Units of t. */
#define CSG_EPS_BOX_EDGE 1e-6

/* POV-Ray's Bounding_Threshold: the count of finite objects and lights from which it builds
 * its bounding tree, whose single-precision box tests decide rays through a box's edges
 * (csg_world_pov_bounding, CsgPrim.pov_bb); found by rendering with POV-Ray 3.7.0.10. */
#define CSG_POV_BOUNDING_THRESHOLD 3

/* POV-Ray's polygon (its frame, its plane test): a squared length below this is no
 * direction when the frame is chosen; a ray running along the plane within this (the unit
 * direction's component along the normal) misses it.  POV-Ray's EPSILON and ZERO_TOLERANCE,
 * both 1e-10, and its polygon's own DEPTH_TOLERANCE, 1e-8 (t in the polygon's frame). */
#define CSG_POV_POLY_EPS 1e-10
#define CSG_POV_POLY_DEPTH 1e-8
/* POV-Ray's EPSILON (1e-10): a box's direction component in its own frame within it of 0
 * runs along that slab (PK_TBOX, as POV-Ray's box decides it).  Unitless, as the direction
 * is not normalised there. */
#define CSG_POV_EPSILON 1e-10
/* A cylinder's or cone's discriminant b^2 - a c within this fraction of its terms' size, b^2 + |a| w
 * (w the constant term's size from the ray's own origin), may have its sign decided by
 * rounding, in qcsg's world-space test or in POV-Ray's canonical one: such a ray (nearly a
 * tangent) is decided as POV-Ray decides it (csg/prim.c pov_cyl_band).  Unitless; each
 * computation rounds by a few units of 2^-53 of that size, so 1e-13 (about 450 of them)
 * is ample, and a larger value only sends more rays to the slower exact test. */
#define CSG_POV_CYL_BAND 1e-13
/* An end of a cylinder's or cone's side whose point lies within this fraction of the ray's distance
 * from the solid (plus its size) of a cap's plane may be taken or dropped by rounding in
 * POV-Ray's test of its z (a ray through the rim, or along a cap's plane): such a ray is
 * decided as POV-Ray decides it (csg/prim.c pov_cyl_rim).  Unitless; both computations
 * round by a few units of 2^-53 of that distance, so 1e-12 is ample. */
#define CSG_POV_CYL_RIM 1e-12
/* POV-Ray's MIN_ISECT_DEPTH (1e-4 along a unit ray; the renderer's RENDER_HIT_MIN is the
 * same number): its bounding-box test of an object passes only a box that extends past it
 * (csg/povframe.c prim_pov_object_bbox). */
#define CSG_POV_MIN_ISECT_DEPTH 1e-4
/* POV-Ray's MAX_DISTANCE: no hit farther along a unit ray. */
#define CSG_POV_MAX_DISTANCE 1e7

/* Infinity as a double (math.h gives a float, which -Wdouble-promotion rejects). */
#define CSG_INF ((double)INFINITY)

#endif
