/* mesh.h - private to csg/: triangle meshes and planar polygons compiled into world space
 * (mesh.c).  A closed mesh is a solid (WN_MESH in the tree, intervals from its sorted hits);
 * an open mesh or a polygon is a surface: no inside, drawn apart from the solids. */
#ifndef QCSG_MESH_H
#define QCSG_MESH_H

#include "kernel.h"

/* A triangle's corners in world space, counter-clockwise seen from outside: the right-hand
 * normal (p1 - p0) x (p2 - p0) points out of the solid.  Shared corners are bit-identical
 * copies, which the watertight test relies on. */
typedef struct MeshTri { double p[3][3]; } MeshTri;

typedef struct Mesh {
    uint32_t ntris;
    MeshTri *tris;          /* in the BVH's leaf order: a leaf holds tris[first, first+count) */
    double (*cn)[3][3];     /* per triangle, unit corner normals for smooth shading; NULL: flat */
    bool cn_local;          /* cn are the given normals in the mesh's own space: the
                               interpolated sum is carried to the world by nt (M^-T), as
                               POV-Ray's smooth triangles are; else cn are world normals */
    double nt[3][3];
    const Bvh *bvh;         /* over tris, NULL for a polygon */
    bool surface;           /* no inside: an open mesh, or a polygon */
    bool holed;             /* triangles left out at a point that is not finite: a surface */
    /* polygon3d: loops of world points on the plane n.p = d, tested in 2D on axes ax, ay */
    bool polygon;
    uint8_t rule;           /* CSG_RULE_* */
    uint32_t npts, nloops;
    double (*pts)[3];
    uint32_t *loop_start;   /* nloops + 1 offsets into pts */
    double n[3], d;
    int ax, ay;
    /* an even-odd polygon3d as POV-Ray's polygon tests it (pov_polygon_frame): the points in
     * the order the export writes them (each loop closed by its first point), in 2D in
     * POV-Ray's frame of the plane; a ray goes into that frame by the rows of inv (the first
     * three map x, y, z, the fourth is the translation) */
    bool pov;
    uint32_t pov_count;
    double (*pov_uv)[2];
    double pov_inv[4][3];
    CsgBox ray_box;         /* polygon: box, grown by CSG_EPS_BOX_PAD, for the ray's box test */
    /* for messages */
    const char *what;       /* "polyhedron", "import" or "polygon3d" */
    const CsgNode *node;    /* where it was written */
    int topology;           /* CsgTopology */
    uint32_t bad_edge[2];
    double volume;          /* world units^3; NaN for a surface */
    CsgBox box;
} Mesh;

/* The world's surfaces, a list in its arena. */
typedef struct MeshSurface { const CsgPrim *prim; struct MeshSurface *next; } MeshSurface;

/* Fills p from a CSG_POLYHEDRON node under the world matrix m, the mesh itself in w's arena.
 * Returns 1, 0 when there is nothing to build (no triangle, a singular matrix), -1 when out
 * of memory. */
int mesh_prim_from_node(CsgWorld *w, const CsgNode *n, const CsgMat4 *m, CsgPrim *p,
                        const char **err);
/* Once the tree is built: lists the surfaces in w->surfaces, and sets *err (text in w->msg)
 * for a surface under an intersection or a difference, which needs a solid.  Returns -1 when
 * out of memory, else 0. */
int mesh_world_finish(CsgWorld *w, const char **err);

/* The intervals of the whole line of r inside the closed mesh of p, appended at the top of
 * the scratch (s->top moves past them); their count goes to *count.  A surface gives none.
 * Returns 0, or -1 when out of memory. */
int mesh_spans(const CsgPrim *p, const KRay *r, CsgScratch *s, CsgStats *st, size_t *count);
/* Is x inside the closed mesh (winding number of a ray from x)?  False for a surface. */
bool mesh_inside(const Mesh *m, const double x[3]);
/* The unit normal at an end on a mesh: the face's outward normal, or the corner normals
 * interpolated by the barycentric coordinates of x; reversed when e->flip. */
void mesh_end_normal(const CsgEnd *e, const double x[3], double n[3]);

/* The nearest surface crossing of r with tmin < t < tmax: returns true and fills *hit. */
bool mesh_surfaces_first_hit(const CsgWorld *w, const CsgRay *r, double tmin, double tmax,
                             CsgStats *st, CsgEnd *hit);
/* Does any surface cross r with tmin < t < tmax? */
bool mesh_surfaces_occluded(const CsgWorld *w, const CsgRay *r, double tmin, double tmax,
                            CsgStats *st);

/* ---- the tests, exposed for the unit tests ------------------------------------------------ */

/* A ray prepared for watertight triangle tests: the axis kz where |d| is largest, the other
 * two (kx, ky, swapped when d[kz] < 0 to keep handedness) and the shear that maps d to the
 * z axis. */
typedef struct TriRay {
    double o[3];
    int kx, ky, kz;
    double sx, sy, sz;
    bool ok;                /* false for a zero direction */
} TriRay;

void tri_ray_init(TriRay *q, const CsgRay *r);
/* Does the line of the ray cross triangle tr?  Returns +1 entering the solid (the face looks
 * at the ray), -1 leaving it, 0 for a miss; the parameter goes to *t and the barycentric
 * weights of the corners to b (may be NULL). */
int tri_hit(const TriRay *q, const MeshTri *tr, double *t, double b[3]);
/* Is the 2D point (u, v), on the polygon's projection axes, inside it by its rule? */
bool polygon_contains(const Mesh *m, double u, double v);
/* The crossing of r with a polygon's plane at tmin < t < tmax, inside the polygon. */
bool polygon_hit(const Mesh *m, const CsgRay *r, double tmin, double tmax, double *t);

#endif
