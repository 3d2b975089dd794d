/* csg.h - the public face of the geometry module: memory, arenas and the scene model.
 *
 * The scene model is plain data: a tree of CsgNode over primitives, transforms and
 * materials, plus the camera, lights and background.  It is the only thing that crosses
 * from lang/ (which builds it) to render/ (which draws it).  csg/ depends on libc and libm.
 */
#ifndef QCSG_CSG_H
#define QCSG_CSG_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* ---- Memory ------------------------------------------------------------------------------ */

/* All heap traffic of qcsg goes through csg_mem_realloc, so counting, limits and failure
 * injection have one home.  A CsgMem counts the live bytes of one owner against a limit. */
typedef struct CsgMem {
    size_t used;  /* live bytes allocated through this counter */
    size_t peak;  /* highest value of used */
    size_t limit; /* 0: no limit; otherwise allocations that would pass it fail */
} CsgMem;

/* Resizes p from old_size to new_size bytes (p NULL: allocate; new_size 0: free, returns NULL).
 * Returns NULL when the system is out of memory or the limit would be passed; p is then
 * untouched and still owned by the caller.  m may be NULL (no counting). */
void *csg_mem_realloc(CsgMem *m, void *p, size_t old_size, size_t new_size);
void csg_mem_free(CsgMem *m, void *p, size_t size);

/* A bump allocator: blocks chained together, freed all at once. */
typedef struct CsgArenaBlock CsgArenaBlock;
typedef struct CsgArena {
    CsgMem *mem;          /* counter charged for the blocks */
    CsgArenaBlock *head;  /* newest block first */
    size_t bytes;         /* total bytes handed out */
} CsgArena;

void csg_arena_init(CsgArena *a, CsgMem *mem);
/* Returns size bytes aligned for any type, zeroed; NULL when out of memory. */
void *csg_arena_alloc(CsgArena *a, size_t size);
/* Copies n bytes of s and appends a NUL; NULL when out of memory. */
char *csg_arena_strndup(CsgArena *a, const char *s, size_t n);
void csg_arena_fini(CsgArena *a);

/* ---- Linear algebra ------------------------------------------------------------------------ */

typedef struct { double x, y, z; } CsgVec3;
/* A 4x4 affine matrix, row-major, column-vector convention: p' = M p. */
typedef struct { double m[4][4]; } CsgMat4;

void csg_mat4_identity(CsgMat4 *out);
/* out = a * b; out may alias a or b. */
void csg_mat4_mul(const CsgMat4 *a, const CsgMat4 *b, CsgMat4 *out);
/* Is m a translation (its 3x3 part exactly the identity)? */
bool csg_mat4_moves_only(const CsgMat4 *m);

/* ---- The scene model --------------------------------------------------------------------- */

/* Node kinds.  ORDER CsgKind: keep csg_kind_name's table in scene.c in this order. */
typedef enum CsgKind {
    /* operations over children */
    CSG_GROUP,        /* implicit union: a block, a loop, a module call */
    CSG_UNION,
    CSG_DIFFERENCE,   /* first child minus all the others */
    CSG_INTERSECTION,
    CSG_TRANSFORM,    /* children under an affine matrix */
    CSG_MATERIAL,     /* children painted with a colour and a finish */
    CSG_RESIZE,       /* children fitted to a size; resolved by the kernel */
    /* solids */
    CSG_CUBE,         /* box [0,size] or centred */
    CSG_SPHERE,
    CSG_CYLINDER,     /* frustum along +z; also cones and open tubes */
    CSG_POLYHEDRON,
    CSG_ELLIPSOID,
    CSG_PARABOLOID,
    CSG_HYPERBOLOID,
    CSG_PLANE,        /* half-space n.p <= d */
    CSG_QUADRIC,      /* general quadric, negative inside */
    CSG_KIND_COUNT
} CsgKind;

/* Modifier flags kept from the script (OpenSCAD's # and %). */
enum { CSG_FLAG_HIGHLIGHT = 1, CSG_FLAG_BACKGROUND = 2 };

/* The deepest a scene's tree may nest (a node's depth: 1 for a leaf, 1 + its deepest
 * child's).  lang refuses a deeper scene with an error; csg/ and render/ walk trees
 * recursively, and the threads that do (the command line's, the render workers) get
 * stacks sized for this depth. */
enum { CSG_MAX_DEPTH = 100000 };

/* Fragment settings of OpenSCAD primitives: kept for the .csg dump, facet nothing. */
typedef struct CsgFrag { double fn, fa, fs; } CsgFrag;

/* The finish terms of POV-Ray 3.7; a term is used only when its bit is set in CsgMaterial.set. */
enum {
    CSG_MAT_COLOR = 1 << 0, CSG_MAT_AMBIENT = 1 << 1, CSG_MAT_DIFFUSE = 1 << 2,
    CSG_MAT_BRILLIANCE = 1 << 3, CSG_MAT_PHONG = 1 << 4, CSG_MAT_PHONG_SIZE = 1 << 5,
    CSG_MAT_SPECULAR = 1 << 6, CSG_MAT_ROUGHNESS = 1 << 7, CSG_MAT_METALLIC = 1 << 8,
    CSG_MAT_REFLECTION = 1 << 9
};
typedef struct CsgMaterial {
    unsigned set;        /* CSG_MAT_* bits of the terms given */
    double color[4];     /* linear rgba in 0..1; -1 in rgb means "unset" (scheme colour) */
    double ambient, diffuse, brilliance, phong, phong_size, specular, roughness, metallic;
    double reflection;
    bool is_color;       /* written as color() (true) or material() (false) */
} CsgMaterial;

/* Does m give a colour?  It must be set and usable: not OpenSCAD's -1 for an unknown name,
 * nor with an infinite or nan component (which color() keeps for the tree, as OpenSCAD
 * does).  Otherwise the inherited colour, or the default, shows, in the renderer and the
 * POV-Ray export alike. */
static inline bool csg_material_has_color(const CsgMaterial *m)
{
    bool finite = true;
    for (int i = 0; i < 3; i++)
        finite &= m->color[i] - m->color[i] == 0.0;  /* false for inf and nan */
    return (m->set & CSG_MAT_COLOR) && m->color[0] >= 0 && finite;
}

/* Where an imported mesh came from, as OpenSCAD writes import() in its tree. */
typedef struct CsgImport {
    const char *file;      /* as written in the script */
    const char *layer;
    double origin[2], scale;  /* kept for the dump; STL and OFF ignore them, as OpenSCAD does */
    CsgFrag frag;
    int64_t timestamp;     /* the file's modification time (s since 1970), 0 if unreadable */
} CsgImport;

/* What csg_mesh_check finds in a polyhedron's faces.  ORDER CsgTopology: keep the text table
 * csg_topology_text in mesh.c in this order. */
typedef enum CsgTopology {
    CSG_TOPO_UNKNOWN,      /* not checked yet: the kernel checks it */
    CSG_TOPO_CLOSED,       /* every edge in exactly two faces, traversed once each way */
    CSG_TOPO_OPEN,         /* an edge belongs to one face only */
    CSG_TOPO_NONMANIFOLD,  /* an edge belongs to more than two faces */
    CSG_TOPO_MISWOUND,     /* two faces traverse an edge the same way */
    CSG_TOPO_EMPTY         /* no face with three distinct points */
} CsgTopology;

/* Point-in-polygon rules of polygon3d. */
enum { CSG_RULE_EVENODD, CSG_RULE_NONZERO };

typedef struct CsgNode CsgNode;
struct CsgNode {
    CsgKind kind;
    unsigned flags;        /* CSG_FLAG_* */
    uint32_t line, col;    /* source place of the instantiation, for messages; 0 unknown */
    uint32_t file;         /* ... in the file CsgScene.files[file] */
    uint32_t depth;        /* 1 for a leaf, else 1 + the deepest child's, at most
                              CSG_MAX_DEPTH (set by lang; 0 where unknown) */
    size_t count;          /* children */
    CsgNode **children;
    union {
        const char *label;    /* CSG_GROUP: the operation as written (render, hull), or NULL */
        const CsgMat4 *matrix;                              /* CSG_TRANSFORM */
        const CsgMaterial *material;                        /* CSG_MATERIAL */
        struct { double size[3]; double autosz[3]; uint32_t convexity; } resize; /* CSG_RESIZE
                                                   (convexity: for the tree only) */
        struct { double size[3]; bool center; } cube;
        struct { double r; CsgFrag frag; } sphere;
        struct { double h, r1, r2; bool center, open; CsgFrag frag; } cylinder;
        struct {
            const double *points;     /* 3 per point */
            size_t npoints;
            const uint32_t *indices;  /* all faces' point indices, concatenated */
            const uint32_t *face_start; /* nfaces+1 offsets into indices */
            size_t nfaces;
            double convexity;
            /* qcsg's mesh extensions (docs/language.md 19.14); zero for plain OpenSCAD */
            const CsgImport *import;  /* import(): where the mesh came from, else NULL */
            const double *normals;    /* 3 per point for smooth shading, or NULL */
            double crease;            /* degrees; > 0: smooth normals within this angle */
            bool polygon;             /* polygon3d(): one planar polygon, faces are its paths */
            uint8_t rule;             /* CSG_RULE_* of a polygon */
            uint8_t topology;         /* CsgTopology, as found by lang (or UNKNOWN) */
            uint32_t bad_edge[2];     /* the first bad edge's point indices, if not CLOSED */
        } poly;
        struct { double r[3]; } ellipsoid;
        struct { double r, h; bool bounded; } paraboloid;
        struct { double r, c, h; int sheets; bool center, bounded; } hyperboloid;
        struct { double n[3]; double d; } plane;
        struct { const double *coef; } quadric;  /* 10 values, A..J of Ax2+By2+Cz2+Dxy+Exz+Fyz+Gx+Hy+Iz+J */
    } u;
};

typedef enum { CSG_CAMERA_PERSPECTIVE, CSG_CAMERA_ORTHOGRAPHIC } CsgCameraKind;
typedef struct CsgCamera {
    CsgCameraKind kind;
    double eye[3], look_at[3], up[3];
    double fov;            /* degrees, vertical for perspective; ortho: view height if > 0 */
} CsgCamera;

typedef enum { CSG_LIGHT_POINT, CSG_LIGHT_DIRECTIONAL } CsgLightKind;
typedef struct CsgLight {
    CsgLightKind kind;
    double position[3];    /* point: location; directional: where the light comes from */
    double color[3];
    bool shadowless;
    double fade_distance;  /* 0: no fading */
    double fade_power;
    uint32_t line, col;    /* source place of the light() call, as CsgNode's; 0 unknown */
    uint32_t file;
} CsgLight;

/* The evaluated scene.  Every pointer in it points into arena. */
typedef struct CsgScene {
    CsgArena arena;
    size_t count;          /* top-level objects */
    CsgNode **roots;
    bool has_camera;
    CsgCamera camera;
    size_t nlights;
    CsgLight *lights;
    bool has_background;
    double background[3];
    size_t primitives;     /* solids in the tree (for statistics and limits) */
    const char **files;    /* the source files as messages name them (CsgNode.file) */
    size_t nfiles;
} CsgScene;

/* Where a node was written, for a message: its file (NULL if unknown), line and column. */
typedef struct CsgPlace { const char *file; uint32_t line, col; } CsgPlace;
CsgPlace csg_node_place(const CsgScene *s, const CsgNode *n);
/* The same for a light of s (NULL, or one of the renderer's defaults: no place). */
CsgPlace csg_light_place(const CsgScene *s, const CsgLight *l);

/* Returns a new empty scene whose arena charges mem, or NULL when out of memory. */
CsgScene *csg_scene_new(CsgMem *mem);
/* Frees the scene and everything in its arena; NULL is a no-op. */
void csg_scene_free(CsgScene *s);
/* Returns a zeroed node of kind k in the scene's arena, or NULL when out of memory. */
CsgNode *csg_node_new(CsgScene *s, CsgKind k);
/* The OpenSCAD/qcsg name of a kind ("cube", "group", ...): static storage. */
const char *csg_kind_name(CsgKind k);
/* True for the solid kinds (CSG_CUBE .. CSG_QUADRIC). */
bool csg_kind_is_solid(CsgKind k);
/* Are solid n's own parameters (sizes, radii, coefficients, points) finite numbers?  One that
 * is not is left out of the world and of the POV-Ray export alike. */
bool csg_node_finite(const CsgNode *n);

/* ---- The geometry kernel: exact solids and ray intervals ---------------------------------- */

/* A ray p(t) = o + t d, world units; d need not be unit length (t is then in units of |d|). */
typedef struct CsgRay { double o[3], d[3]; } CsgRay;

/* An axis-aligned box; an empty box has lo > hi, an unbounded one infinite ends. */
typedef struct CsgBox { double lo[3], hi[3]; } CsgBox;

typedef struct CsgPrim CsgPrim;

/* One end of an interval: where the ray crosses a surface of a primitive.  prim is NULL at an
 * infinite end.  flip: the solid's inside is on the surface's outer side here (the surface
 * bounds a subtracted solid), so its normal must be reversed. */
typedef struct CsgEnd {
    double t;
    const CsgPrim *prim;
    uint8_t surface;       /* 0: the quadric; 1..: the primitive's planes */
    uint8_t flip;
    uint32_t tri;          /* a mesh's triangle (meshes only) */
} CsgEnd;

/* The part of the ray inside a solid from in.t to out.t (in.t < out.t, or in.t = out.t for
 * a graze: a box the ray only touches at an edge, which POV-Ray shows). */
typedef struct CsgInterval { CsgEnd in, out; } CsgInterval;

/* Sorted, disjoint intervals: items[i].out.t < items[i+1].in.t. */
typedef struct CsgSpans { size_t count; CsgInterval *items; } CsgSpans;

/* Per-thread working memory for ray queries: a stack of interval storage that grows only when
 * a list outgrows it (never per ray once warm). */
typedef struct CsgScratch {
    CsgMem *mem;
    CsgInterval *buf;
    size_t top, cap;
    bool failed;   /* set (and left set) when a query could not grow the scratch: that
                      query answered "nothing found", so its caller must report the error */
} CsgScratch;

/* Counters per thread, as POV-Ray's statistics (add them up across threads). */
typedef struct CsgStats {
    uint64_t rays, box_tests, prim_tests, csg_evals;
} CsgStats;

/* A scene compiled for ray queries: transforms folded into world-space primitives. */
typedef struct CsgWorld CsgWorld;

/* Compiles the solids of a scene.  Returns NULL when out of memory, and sets *err for a
 * construct the kernel cannot represent (static text, or text in the world valid until
 * csg_world_free: an open mesh used as a solid names its first bad edge).  The world keeps pointers into the
 * scene (materials), which must outlive it. */
CsgWorld *csg_world_build(const CsgScene *s, CsgMem *mem, const char **err);
void csg_world_free(CsgWorld *w);
/* The world's warnings (a mesh that is not closed, drawn as a surface; a solid with a
 * non-finite parameter, left out) by kind, in the order each kind first came: for kind i,
 * the first warning's text (in the world), or NULL past the last kind; *count gets how many
 * of that kind there are, *where (if where is not NULL) the node the first is about. */
const char *csg_world_warning(const CsgWorld *w, size_t i, size_t *count,
                              const CsgNode **where);
/* The node csg_world_build's error is about (a surface under an intersection), or NULL. */
const CsgNode *csg_world_error_at(const CsgWorld *w);
/* POV-Ray's bounding, for rendering as POV-Ray renders: a scene of at least three finite
 * objects and light sources together (its top-level unions split into their solids; planes
 * and other unbounded solids do not count) gets POV-Ray's bounding tree, which tests each
 * object's bounding box in single precision before the object.  That test misses some rays
 * through a box's edges (a box is its own bounding box), so the world's boxes in such places
 * then do as well.  In any scene POV-Ray also tests each of its top-level objects (boxes,
 * spheres, planes and polynomials aside) against the object's own box in single precision,
 * which a ray with no x direction on an x face of it misses: top-level cylinders, cones and
 * differences or intersections of known solids then take that test too, for the rays with
 * a zero direction component.  Call once after csg_world_build, with the lights the render
 * uses; a world queried for anything else (the language's geometry queries) leaves it. */
void csg_world_pov_bounding(CsgWorld *w, size_t nlights);
/* The scale along x, y, z that resize() node n applies to children whose bounds are box:
 * size / extent where a size is given, the largest such ratio on an axis marked auto, 1
 * elsewhere.  (The kernel's build and the POV-Ray export share it.) */
void csg_resize_scale(const CsgNode *n, const CsgBox *box, double s[3]);
/* The world's bounds (infinite where an unbounded solid is not clipped). */
CsgBox csg_world_bounds(const CsgWorld *w);

void csg_scratch_init(CsgScratch *s, CsgMem *mem);
void csg_scratch_fini(CsgScratch *s);

/* The intervals of the whole line of r inside the world's solids.  out->items point into the
 * scratch, valid until the next query with it.  Returns 0, or -1 (and sets s->failed) when
 * out of memory. */
int csg_world_spans(const CsgWorld *w, const CsgRay *r, CsgScratch *s, CsgStats *st,
                    CsgSpans *out);
/* True if p is inside some solid of the world (boundary points may go either way). */
bool csg_world_inside(const CsgWorld *w, const double p[3]);
/* True if p is inside a top-level solid whose every surface is drawn: not an open cylinder or
 * cone (nor anything holding one), which light and sight leave through its open ends. */
bool csg_world_enclosed(const CsgWorld *w, const double p[3]);
/* True if p is inside a solid of a union below the top level (under a difference or an
 * intersection) whose bounds meet another solid's of that union: where an eye sees the
 * union merged here, and each of its solids' surfaces in POV-Ray. */
bool csg_world_inside_nested_overlap(const CsgWorld *w, const double p[3]);
/* The outward unit normal of the surface at an interval end, at the point p on it. */
void csg_end_normal(const CsgEnd *e, const double p[3], double n[3]);
/* The first crossing of r's surfaces with t > tmin: returns true and fills *hit.  The top
 * level is POV-Ray's union, each solid with its own surfaces: a ray starting inside a solid
 * (past tmin) meets the surfaces of the solids it overlaps or touches, a face two touching
 * boxes share; below the top level a union is a merged solid.  Out of memory it returns
 * false and sets s->failed (as csg_world_occluded does). */
bool csg_world_first_hit(const CsgWorld *w, const CsgRay *r, double tmin, CsgScratch *s,
                         CsgStats *st, CsgEnd *hit);

/* Does every ray from eye with a direction in the cone over the quadrilateral dirs[0..3]
 * (a tile's corner rays, in order around it, not unit) miss every solid?  True only where
 * that is certain, by a margin far above rounding, for a world whose first hits start with
 * a box test (a root of a few solids, or a top-level BVH with nothing unbounded): then the
 * first hit of each such ray is none, and st gets the counts that `rays` calls of
 * csg_world_first_hit would have added.  False (nothing counted) otherwise. */
bool csg_world_cone_misses(const CsgWorld *w, const double eye[3], const double *const dirs[4],
                           uint64_t rays, CsgStats *st);

/* csg_world_first_hit for four rays, ray i with its own scratch s[i]: got[i] and hit[i] are
 * what csg_world_first_hit gives for it, bit for bit, and the counters add up the same.
 * Rays of one octant with no zero direction component go together on a CPU with AVX:
 * through a top-level BVH, a node is opened once for every ray that reaches it and its
 * boxes are tested against the four rays at once, while each ray still meets its own leaves
 * in its own order; spheres, capped axis cylinders and cones (in leaves, or in a root of a
 * few solids) are tested in four lanes.  Other rays are traced one after another.  Meant
 * for neighbouring camera rays, which mostly cross the same nodes. */
void csg_world_first_hit4(const CsgWorld *w, const CsgRay r[4], double tmin,
                          CsgScratch *const s[4], CsgStats *st, CsgEnd hit[4], bool got[4]);

/* True if a visible surface crosses r strictly between tmin and tmax (a shadow ray).  Out of
 * memory it returns false and sets s->failed.  st may be NULL. */
bool csg_world_occluded(const CsgWorld *w, const CsgRay *r, double tmin, double tmax,
                        CsgScratch *s, CsgStats *st);
/* csg_world_occluded with POV-Ray's shadow cache: *hint names the top-level solid that
 * blocked an earlier shadow ray (1 + its index among the world's top-level solids; 0 for
 * none), which is tested first, as neighbouring shadow rays towards one light are often
 * blocked by the same solid.  When another solid blocks, *hint is set to it; otherwise it is
 * left alone.  Keep one hint per light and per thread, starting at 0.  The answer is
 * csg_world_occluded's whatever the hint: a stale or out-of-range value only costs the
 * time of one test.  hint may be NULL (no cache). */
bool csg_world_occluded_hint(const CsgWorld *w, const CsgRay *r, double tmin, double tmax,
                             CsgScratch *s, CsgStats *st, uint32_t *hint);
/* csg_world_occluded_hint for the rays r[i] with bit i of `rays` set, ray i with its own
 * window tmin to tmax[i] and scratch s[i]: blocked[i] is its answer (false for the other
 * slots).  The answers are csg_world_occluded's; the hint is shared, read at the start and
 * left at the last ray's blocker, so the counters can differ from four calls.  Rays of one
 * octant with no zero direction component go together on a CPU with AVX, through a
 * top-level union with a BVH (a node is opened once for the rays that reach it; a ray
 * leaves when blocked) or a root of a few solids; others go one by one.  For the shadow
 * rays of neighbouring pixels towards one light. */
void csg_world_occluded_hint4(const CsgWorld *w, const CsgRay r[4], unsigned rays, double tmin,
                              const double tmax[4], CsgScratch *const s[4], CsgStats *st,
                              uint32_t *hint, bool blocked[4]);
/* The material of the primitive at an interval end (the innermost material around it in the
 * scene), or NULL for the default. */
const CsgMaterial *csg_end_material(const CsgEnd *e);
/* A number for the primitive at an end: 1 + its index in the world; 0 at an infinite end. */
uint32_t csg_end_object(const CsgEnd *e);
/* Whether an end is a surface that can be seen (an open cylinder's caps are not). */
bool csg_end_visible(const CsgEnd *e);

/* The volume of the world's solids (world units^3).  Exact when the world is one primitive
 * with a closed form; otherwise a Monte Carlo estimate from `samples` points of the bounding
 * box drawn with `seed`, with its standard error in *err (0 when exact).  Returns NaN for an
 * unbounded world. */
double csg_world_volume(const CsgWorld *w, uint64_t samples, uint64_t seed, double *err);

/* Checks that the faces of a CSG_POLYHEDRON node close a solid: every edge in exactly two
 * faces, traversed once in each direction.  Returns the finding (CSG_TOPO_CLOSED when all is
 * well) with the first bad edge, in face order, in edge[0] -> edge[1] (point indices); -1
 * when out of memory.  Heap scratch is charged to mem. */
int csg_mesh_check(const CsgNode *n, CsgMem *mem, uint32_t edge[2]);
/* A polygon3d's loops as POV-Ray's polygon takes them, as point indices into out (room for
 * 2 * (the node's index count) + 1): each loop split where it comes back to its first point
 * (POV-Ray ends a sub-polygon there), every part of three or more points written closed by
 * its first point, shorter parts dropped.  The even-odd filling is the same: the edges are.
 * Returns the count. */
size_t csg_polygon_pov_loops(const CsgNode *n, uint32_t *out);
/* Would POV-Ray call polygon3d n, exported, degenerate and draw nothing (its points collinear,
 * or one off their plane by more than 1e-10) where qcsg draws it (on their mean plane)?
 * *out gets the answer; false when out of memory. */
bool csg_polygon_pov_degenerate(const CsgNode *n, CsgMem *mem, bool *out);
/* A phrase for a finding ("belongs to one face only"): static storage. */
const char *csg_topology_text(int topology);

/* A polyhedron's faces as the kernel traces them, in the mesh's own space: v[t] are point
 * indices of triangle t (outward counter-clockwise for a closed mesh), normals[t][k] the unit
 * smooth-shading normal at its corner k (given, or within the crease angle) or normals NULL
 * for flat shading.  For exporters: their triangles and normals are then exactly qcsg's. */
typedef struct CsgMeshTris {
    size_t count, cap;
    size_t dropped;        /* triangles left out for a corner that is not finite: the mesh is
                              then open, a surface */
    uint32_t (*v)[3];
    double (*normals)[3][3];
    CsgMem *mem;
} CsgMeshTris;
/* Fills out from a CSG_POLYHEDRON node (not a polygon3d); returns 0, or -1 when out of
 * memory (out is then empty).  The arrays are charged to mem; free with
 * csg_mesh_triangles_free. */
int csg_mesh_triangles(const CsgNode *n, CsgMem *mem, CsgMeshTris *out);
void csg_mesh_triangles_free(CsgMeshTris *t);

/* Roots of a t^2 + 2 b t + c = 0 (note the half b) without cancellation, ascending.
 * Returns how many (0, 1 or 2); a linear equation gives one root. */
int csg_solve_quadratic(double a, double b, double c, double t[2]);

#endif
