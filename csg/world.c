/* world.c - the scene compiled for ray queries: build (transforms and materials folded into
 * world-space primitives, bounds propagated, resize resolved, POV-Ray's bounding marks) and
 * the volume query; the ray queries themselves are worldray.c's. */
#include "kernel.h"
#include "mesh.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* ---- building ---------------------------------------------------------------------------- */

typedef struct Build {
    CsgWorld *w;
    const char *err;
    bool oom;
} Build;

static void *balloc(Build *b, size_t n)
{
    void *p = csg_arena_alloc(&b->w->arena, n);
    if (!p)
        b->oom = true;
    return p;
}

static WNode *build(Build *b, const CsgNode *n, const CsgMat4 *m, const CsgMaterial *mat);

static WNode *op_node(Build *b, WNodeKind k, WNode **kids, size_t count)
{
    WNode *w = balloc(b, sizeof *w);
    WNode **copy = balloc(b, count * sizeof *copy);
    if (!w || !copy)
        return NULL;
    memcpy(copy, kids, count * sizeof *copy);
    w->kind = k;
    w->kids = copy;
    w->count = (uint32_t)count;
    /* bounds: union of the kids; intersection: their overlap; difference: the first kid */
    w->box = k == WN_UNION ? box_empty() : kids[0]->box;
    for (size_t i = 0; i < count; i++) {
        if (k == WN_UNION)
            box_extend(&w->box, &kids[i]->box);
        else if (k == WN_INTERSECTION)
            box_clip(&w->box, &kids[i]->box);
    }
    return w;
}

/* A BVH over the kids of union w, with its spheres' numbers copied in (BvhSphere). */
static void attach_bvh(Build *b, WNode *w)
{
    size_t count = w->count;
    const CsgBox **boxes = csg_mem_realloc(b->w->arena.mem, NULL, 0, count * sizeof *boxes);
    if (!boxes) {
        b->oom = true;
        return;
    }
    for (size_t i = 0; i < count; i++)
        boxes[i] = &w->kids[i]->box;
    Bvh *bvh = bvh_build(&b->w->arena, boxes, (uint32_t)count);
    csg_mem_free(b->w->arena.mem, boxes, count * sizeof *boxes);
    if (!bvh || !(bvh->sph = balloc(b, (count - bvh->nloose + 1) * sizeof *bvh->sph))) {
        b->oom = true;
        return;
    }
    for (size_t j = 0; j < count - bvh->nloose; j++) {
        const WNode *kid = w->kids[bvh->items[j]];
        BvhSphere *q = &bvh->sph[j];
        bool sphere = kid->kind == WN_PRIM && kid->prim->kind == PK_SPHERE;
        for (int i = 0; i < 3; i++)
            q->c[i] = sphere ? kid->prim->center[i] : 0.0;
        q->r2 = sphere ? kid->prim->r2 : (double)NAN;
    }
    w->bvh = bvh;
}

typedef struct NodeList { WNode **items; size_t count, cap; } NodeList;

static void list_push(Build *b, NodeList *l, WNode *n)
{
    if (l->count == l->cap) {
        size_t ncap = l->cap ? 2 * l->cap : 16;
        WNode **p = csg_mem_realloc(b->w->arena.mem, l->items, l->cap * sizeof *p,
                                    ncap * sizeof *p);
        if (!p) {
            b->oom = true;
            return;
        }
        l->items = p;
        l->cap = ncap;
    }
    l->items[l->count++] = n;
}

static void finish(Build *b, WNode *n);

/* Union u takes in the kids of every union below it (union is associative), so the scene's
 * loops of loops of solids become one union with one BVH, which the front-to-back first
 * hit can walk: three materials' loops of 3,000 spheres each were three BVHs a camera ray
 * had to evaluate in full.  Each node is gathered once, at its topmost union. */
static void finish_union(Build *b, WNode *u)
{
    NodeList out = {0}, stack = {0};
    for (uint32_t i = u->count; i-- > 0;)
        list_push(b, &stack, u->kids[i]);
    while (stack.count && !b->oom) {
        WNode *k = stack.items[--stack.count];
        if (k->kind == WN_UNION) {
            for (uint32_t i = k->count; i-- > 0;)
                list_push(b, &stack, k->kids[i]);
            continue;
        }
        finish(b, k);
        list_push(b, &out, k);
    }
    if (!b->oom && out.count != u->count) {
        WNode **kids = balloc(b, out.count * sizeof *kids);
        if (kids) {
            memcpy(kids, out.items, out.count * sizeof *kids);
            u->kids = kids;
            u->count = (uint32_t)out.count;
        }
    } else if (!b->oom) {
        memcpy(u->kids, out.items, out.count * sizeof *u->kids);
    }
    csg_mem_free(b->w->arena.mem, out.items, out.cap * sizeof *out.items);
    csg_mem_free(b->w->arena.mem, stack.items, stack.cap * sizeof *stack.items);
    if (!b->oom && u->count >= BVH_MIN_KIDS)
        attach_bvh(b, u);
}

/* An operation on primitives and on flat operations whose lists cannot outgrow FLAT_SPANS
 * is evaluated in local lists (eval_flat).  Bounds: a union or an intersection has at most
 * its kids' counts together, a difference its first kid's plus one per cutting interval.
 * The bound also limits how deep flat operations nest (each level adds to it). */
static void mark_flat(WNode *n)
{
    unsigned total = 0;
    n->flat = !n->bvh;
    for (uint32_t i = 0; i < n->count && n->flat; i++) {
        const WNode *k = n->kids[i];
        n->flat = k->kind == WN_PRIM || k->flat;
        total += k->kind == WN_PRIM ? 2u : k->nspans;
        n->flat = n->flat && total <= FLAT_SPANS;
    }
    n->nspans = n->flat ? (uint8_t)total : 0;
}

/* The last step of the build: unions flattened and given their BVHs. */
static void finish(Build *b, WNode *n)
{
    if (b->oom)
        return;
    if (n->kind == WN_UNION)
        finish_union(b, n);
    else if (n->kind != WN_PRIM && n->kind != WN_MESH)
        for (uint32_t i = 0; i < n->count; i++)
            finish(b, n->kids[i]);
    if (n->kind != WN_PRIM && n->kind != WN_MESH)
        mark_flat(n);
}

/* The children of n built into kids[] (heap, freed by the caller); empty ones dropped. */
static size_t build_kids(Build *b, const CsgNode *n, const CsgMat4 *m, const CsgMaterial *mat,
                         WNode ***out, bool keep_first_empty)
{
    WNode **kids = csg_mem_realloc(b->w->arena.mem, NULL, 0,
                                   (n->count ? n->count : 1) * sizeof *kids);
    if (!kids) {
        b->oom = true;
        *out = NULL;
        return 0;
    }
    size_t k = 0;
    for (size_t i = 0; i < n->count; i++) {
        WNode *c = build(b, n->children[i], m, mat);
        if (c || (keep_first_empty && i == 0))
            kids[k++] = c;
    }
    *out = kids;
    return k;
}

static const CsgMaterial *merge_material(Build *b, const CsgMaterial *outer,
                                         const CsgMaterial *inner)
{
    if (!outer)
        return inner;
    CsgMaterial *m = balloc(b, sizeof *m);
    if (!m)
        return inner;
    *m = *outer;  /* the child's terms win, term by term, as POV-Ray's innermost texture */
    double *dst[] = {NULL, &m->ambient, &m->diffuse, &m->brilliance, &m->phong,
                     &m->phong_size, &m->specular, &m->roughness, &m->metallic,
                     &m->reflection};
    const double *src[] = {NULL, &inner->ambient, &inner->diffuse, &inner->brilliance,
                           &inner->phong, &inner->phong_size, &inner->specular,
                           &inner->roughness, &inner->metallic, &inner->reflection};
    if (csg_material_has_color(inner)) {
        memcpy(m->color, inner->color, sizeof m->color);
        m->is_color = inner->is_color;  /* color() is sRGB, material(color=) linear */
    }
    for (int k = 1; k < 10; k++)
        if (inner->set & (1u << k))
            *dst[k] = *src[k];
    m->set |= inner->set;
    return m;
}

void world_warn(CsgWorld *w, const CsgNode *at, const char *fmt, ...)
{
    size_t k = 0;
    while (k < w->nkinds && w->warnings[k].fmt != fmt)
        k++;
    if (k == WORLD_WARN_KINDS)  /* more kinds than there are: with the last (never) */
        k--;
    WorldWarning *e = &w->warnings[k];
    if (e->count++)
        return;
    w->nkinds++;
    e->fmt = fmt;
    e->at = at;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(e->text, sizeof e->text, fmt, ap);
    va_end(ap);
}

static WNode *build_prim(Build *b, const CsgNode *n, const CsgMat4 *m, const CsgMaterial *mat)
{
    CsgPrim tmp;
    /* as the POV-Ray export leaves it out.  (A mesh instead drops just the triangles at a
     * non-finite corner, mesh_prim_from_node, and so does the export.) */
    bool mesh = n->kind == CSG_POLYHEDRON && !n->u.poly.polygon;
    const char *what = n->kind == CSG_POLYHEDRON && !mesh ? "polygon3d" : csg_kind_name(n->kind);
    if (!csg_node_finite(n)) {
        world_warn(b->w, n, mesh ? "%s has a point that is not a finite number: the triangles "
                   "at it are left out" : "%s has a parameter that is not a finite number: it "
                   "is left out", what);
        if (!mesh)
            return NULL;
    }
    int ok = n->kind == CSG_POLYHEDRON ? mesh_prim_from_node(b->w, n, m, &tmp, &b->err)
                                       : prim_from_node(n, m, &tmp, &b->err);
    b->oom |= ok < 0;
    if (ok <= 0)
        return NULL;
    CsgPrim *p = balloc(b, sizeof *p);
    WNode *w = balloc(b, sizeof *w);
    if (!p || !w)
        return NULL;
    *p = tmp;
    p->material = mat;
    if (n->kind == CSG_CUBE && !csg_mat4_moves_only(m)) {  /* as POV-Ray's box under a matrix */
        PovBox *pb = balloc(b, sizeof *pb);
        if (!pb)
            return NULL;
        prim_pov_box(n, m, p, pb);
    }
    if (n->kind == CSG_CYLINDER && isfinite(n->u.cylinder.h) && p->has_quadric) {
        /* as POV-Ray's cylinder or cone */
        PovCyl *pc = balloc(b, sizeof *pc);
        if (!pc)
            return NULL;
        if (n->u.cylinder.r1 == n->u.cylinder.r2)
            prim_pov_cyl(n, m, p, pc);
        else
            prim_pov_cone(n, m, p, pc);
    }
    prim_pov_bounds(n, m, p);
    CsgWorld *wd = b->w;
    if (wd->nprims == wd->capprims) {
        size_t ncap = wd->capprims ? wd->capprims * 2 : 64;
        CsgPrim **np = csg_mem_realloc(b->w->arena.mem, b->w->prims,
                                       wd->capprims * sizeof *np, ncap * sizeof *np);
        if (!np) {
            b->oom = true;
            return NULL;
        }
        b->w->prims = np;
        wd->capprims = ncap;
    }
    p->id = (uint32_t)wd->nprims;
    wd->prims[wd->nprims++] = p;
    w->kind = p->mesh ? WN_MESH : WN_PRIM;
    w->prim = p;
    w->box = p->box;
    return w;
}

void csg_resize_scale(const CsgNode *n, const CsgBox *box, double s[3])
{
    double ratio = 0;
    bool have = false;
    for (int i = 0; i < 3; i++) {
        double ext = box->hi[i] - box->lo[i];
        s[i] = 1;
        if (n->u.resize.size[i] > 0 && ext > 0 && isfinite(ext)) {
            s[i] = n->u.resize.size[i] / ext;
            if (!have || s[i] > ratio)
                ratio = s[i];
            have = true;
        }
    }
    for (int i = 0; i < 3; i++)
        if (!(n->u.resize.size[i] > 0) && n->u.resize.autosz[i] && have)
            s[i] = ratio;
}

/* resize(): scale the children's bounds to the new size (0: keep, unless auto). */
static WNode *build_resize(Build *b, const CsgNode *n, const CsgMat4 *m, const CsgMaterial *mat)
{
    CsgBox box = box_empty();
    CsgMat4 id;
    csg_mat4_identity(&id);
    for (size_t i = 0; i < n->count; i++) {
        WNode *c = build(b, n->children[i], &id, mat);
        if (c)
            box_extend(&box, &c->box);
    }
    double s[3];
    csg_resize_scale(n, &box, s);
    CsgMat4 sm, mm;
    csg_mat4_identity(&sm);
    for (int i = 0; i < 3; i++)
        sm.m[i][i] = s[i];
    csg_mat4_mul(m, &sm, &mm);
    WNode **kids;
    size_t k = build_kids(b, n, &mm, mat, &kids, false);
    WNode *w = k == 0 ? NULL : k == 1 ? kids[0] : op_node(b, WN_UNION, kids, k);
    csg_mem_free(b->w->arena.mem, kids, (n->count ? n->count : 1) * sizeof *kids);
    return w;
}

static WNode *build(Build *b, const CsgNode *n, const CsgMat4 *m, const CsgMaterial *mat)
{
    if (b->oom || (n->flags & CSG_FLAG_BACKGROUND))
        return NULL;  /* % subtrees are not part of the result, as in OpenSCAD */
    if (csg_kind_is_solid(n->kind))
        return build_prim(b, n, m, mat);
    if (n->kind == CSG_TRANSFORM) {
        CsgMat4 mm;
        csg_mat4_mul(m, n->u.matrix, &mm);
        WNode **kids;
        size_t k = build_kids(b, n, &mm, mat, &kids, false);
        WNode *w = k == 0 ? NULL : k == 1 ? kids[0] : op_node(b, WN_UNION, kids, k);
        csg_mem_free(b->w->arena.mem, kids, (n->count ? n->count : 1) * sizeof *kids);
        return w;
    }
    if (n->kind == CSG_MATERIAL)
        mat = merge_material(b, mat, n->u.material);
    if (n->kind == CSG_RESIZE)
        return build_resize(b, n, m, mat);
    WNodeKind k = n->kind == CSG_DIFFERENCE ? WN_DIFFERENCE
                  : n->kind == CSG_INTERSECTION ? WN_INTERSECTION : WN_UNION;
    WNode **kids;
    size_t cnt = build_kids(b, n, m, mat, &kids, k != WN_UNION);
    WNode *w = NULL;
    if (k == WN_DIFFERENCE && cnt > BVH_MIN_KIDS && kids[0]) {
        /* a - b1 - ... - bn = a - (b1 u ... u bn): the union gets a BVH, so a ray tests only
         * the cutters near it (a plate with a hundred holes written out one by one) */
        WNode *cut[2] = {kids[0], op_node(b, WN_UNION, kids + 1, cnt - 1)};
        w = cut[1] ? op_node(b, k, cut, 2) : NULL;
    } else if (k == WN_DIFFERENCE && cnt > 0 && kids[0])
        w = cnt == 1 ? kids[0] : op_node(b, k, kids, cnt);
    else if (k == WN_INTERSECTION && cnt > 0 && kids[0] && cnt == n->count)
        w = cnt == 1 ? kids[0] : op_node(b, k, kids, cnt);
    else if (k == WN_UNION && cnt > 0)
        w = cnt == 1 ? kids[0] : op_node(b, k, kids, cnt);
    csg_mem_free(b->w->arena.mem, kids, (n->count ? n->count : 1) * sizeof *kids);
    return w;
}

/* Does a solid of n's have a surface that is none (invisible: an open cylinder's caps)? */
static bool has_hidden(const WNode *n)
{
    if (n->kind == WN_PRIM)
        return n->prim->invisible != 0;
    for (uint32_t i = 0; n->kind != WN_MESH && i < n->count; i++)
        if (has_hidden(n->kids[i]))
            return true;
    return false;
}

/* Camera rays see the top level as POV-Ray's union: each solid's own surfaces.  Merging the
 * solids' intervals gives the same first hit from outside them, since a ray enters the
 * nearest solid through its nearest surface, but not where that entry is a hidden surface:
 * a ball inside an open tube lies inside the merged solid and would vanish.  Top-level
 * solids with a hidden surface are therefore kept apart (w->apart), each tested on its own,
 * and the rest merged as before (w->view_root; root itself when nothing is apart).  Shadow
 * rays test every top-level solid on its own anyway. */
static void split_apart(Build *b, CsgWorld *w)
{
    WNode *r = w->root;
    w->view_root = r;
    if (!r)
        return;
    WNode **kids = r->kind == WN_UNION ? r->kids : &w->root;
    uint32_t count = r->kind == WN_UNION ? r->count : 1, nrest = 0;
    for (uint32_t i = 0; i < count; i++)
        w->napart += has_hidden(kids[i]);
    if (!w->napart)
        return;
    w->apart = balloc(b, w->napart * sizeof *w->apart);
    WNode **rest = balloc(b, count * sizeof *rest);
    if (!w->apart || !rest)
        return;
    w->napart = 0;
    for (uint32_t i = 0; i < count; i++) {
        if (has_hidden(kids[i]))
            w->apart[w->napart++] = kids[i];
        else
            rest[nrest++] = kids[i];
    }
    if (nrest <= 1) {
        w->view_root = nrest ? rest[0] : NULL;
        return;
    }
    /* a union of finished solids: finish_union's last steps, not its kids' again */
    WNode *u = op_node(b, WN_UNION, rest, nrest);
    if (!u)
        return;
    if (nrest >= BVH_MIN_KIDS)
        attach_bvh(b, u);
    mark_flat(u);
    w->view_root = u;
}

/* POV-Ray's bounding tree tests each top-level object's single-precision bounding box before
 * the object (a top-level union split into its kids, which the root's flattening has done
 * already).  A box is its own bounding box, and it bounds a difference it is the first
 * operand of and, near enough, an intersection it is an operand of: those boxes take the
 * test (CsgPrim.pov_bb).  A union inside an operation is tested only as a whole by POV-Ray,
 * so its kids do not. */
static void mark_pov_object(CsgWorld *w, const WNode *n)
{
    if (n->kind == WN_PRIM)
        prim_mark_pov_bbox(w->prims[n->prim->id]);
    else if (n->kind == WN_DIFFERENCE)
        mark_pov_object(w, n->kids[0]);
    else if (n->kind == WN_INTERSECTION)
        for (uint32_t i = 0; i < n->count; i++)
            mark_pov_object(w, n->kids[i]);
}

/* POV-Ray's bounding box of n as its CSG objects compute theirs (CSG::Compute_BBox), in
 * double, from its solids' single-precision ones: an intersection's is the intersection of
 * its operands' boxes, a difference's its first operand's (the others are inverted), a
 * union's the union.  False where a solid's box is not known (CsgPrim.pob). */
static bool pov_csg_bounds(const WNode *n, double mn[3], double mx[3])
{
    if (n->kind == WN_PRIM) {
        const CsgPrim *p = n->prim;
        if (!p->has_pob)
            return false;
        for (int i = 0; i < 3; i++) {
            mn[i] = (double)p->pob[i];
            mx[i] = (double)p->pob[i] + (double)p->pob[3 + i];  /* Make_min_max_from_BBox */
        }
        return true;
    }
    if (n->kind == WN_MESH || n->count == 0)
        return false;
    if (n->kind == WN_DIFFERENCE)
        return pov_csg_bounds(n->kids[0], mn, mx);
    bool isect = n->kind == WN_INTERSECTION;
    for (int i = 0; i < 3; i++) {
        mn[i] = isect ? -2e10 : 2e10;  /* BOUND_HUGE */
        mx[i] = isect ? 2e10 : -2e10;
    }
    for (uint32_t k = 0; k < n->count; k++) {
        double a[3], b[3];
        if (!pov_csg_bounds(n->kids[k], a, b))
            return false;
        for (int i = 0; i < 3; i++) {
            mn[i] = isect ? (a[i] > mn[i] ? a[i] : mn[i]) : (a[i] < mn[i] ? a[i] : mn[i]);
            mx[i] = isect ? (b[i] < mx[i] ? b[i] : mx[i]) : (b[i] > mx[i] ? b[i] : mx[i]);
        }
    }
    return true;
}

/* A top-level operation's box as POV-Ray keeps it: NULL where it is not known, empty (POV-Ray
 * then keeps its first, huge one) or longer than CRITICAL_LENGTH (1e10) on an axis. */
static const float *pov_csg_box(CsgWorld *w, const WNode *n)
{
    double mn[3], mx[3];
    if (!pov_csg_bounds(n, mn, mx))
        return NULL;
    float *b = csg_arena_alloc(&w->arena, 6 * sizeof *b);
    if (!b)
        return NULL;
    for (int i = 0; i < 3; i++) {
        if (mn[i] > mx[i])
            return NULL;
        b[i] = (float)mn[i];
        b[3 + i] = (float)(mx[i] - mn[i]);
        if (b[3 + i] > 1e10f)
            return NULL;
    }
    return b;
}

void csg_world_pov_bounding(CsgWorld *w, size_t nlights)
{
    const WNode *r = w->root;
    if (!r)
        return;
    WNode *const *kids = r->kind == WN_UNION ? r->kids : &w->root;
    uint32_t count = r->kind == WN_UNION ? r->count : 1;
    size_t finite = nlights;
    for (uint32_t i = 0; i < count; i++)
        finite += box_finite(&kids[i]->box);
    bool tree = finite >= CSG_POV_BOUNDING_THRESHOLD;
    /* POV-Ray tests each of its top-level objects but boxes, spheres, planes, polynomials
     * and triangles against its own single-precision bounding box first (Intersect_BBox):
     * the cylinders and cones among them take that test (CsgPrim.pov_obb).  Its objects are
     * the top level's solids where it builds its bounding tree (which splits the top-level
     * unions), else the scene's roots (CsgPrim.pov_root). */
    for (uint32_t i = 0; i < count; i++) {
        WNode *k = kids[i];
        if (k->kind == WN_PRIM && k->prim->pcyl) {
            CsgPrim *p = w->prims[k->prim->id];
            p->pov_obb = tree || p->pov_root;
        } else if ((k->kind == WN_DIFFERENCE || k->kind == WN_INTERSECTION) &&
                   (tree || k->pov_root)) {
            k->obb = pov_csg_box(w, k);
        }
    }
    if (!tree)
        return;
    for (uint32_t i = 0; i < count; i++)
        if (box_finite(&kids[i]->box))
            mark_pov_object(w, kids[i]);
}

/* POV-Ray's difference and intersection gather their operands' hits on a stack of their own
 * and pass them on in reverse order, where a union passes them straight on; of two equal
 * hits the first one passed on wins.  So a box that a ray only touches at an edge shows the
 * face the ray enters by under an odd number of differences and intersections, the face
 * it leaves by under an even number (CsgPrim.touch_in). */
static void mark_touch(CsgWorld *w, const WNode *n, bool odd)
{
    if (n->kind == WN_PRIM) {
        w->prims[n->prim->id]->touch_in = odd;
        return;
    }
    if (n->kind == WN_DIFFERENCE || n->kind == WN_INTERSECTION)
        odd = !odd;
    for (uint32_t i = 0; i < n->count; i++)
        mark_touch(w, n->kids[i], odd);
}

CsgWorld *csg_world_build(const CsgScene *s, CsgMem *mem, const char **err)
{
    CsgWorld *w = csg_mem_realloc(mem, NULL, 0, sizeof *w);
    if (!w)
        return NULL;
    memset(w, 0, sizeof *w);
    csg_arena_init(&w->arena, mem);
    Build b = {0};
    b.w = w;
    CsgMat4 id;
    csg_mat4_identity(&id);
    WNode **roots = csg_mem_realloc(mem, NULL, 0, (s->count ? s->count : 1) * sizeof *roots);
    size_t k = 0;
    for (size_t i = 0; roots && i < s->count; i++) {
        WNode *r = build(&b, s->roots[i], &id, NULL);
        if (r)
            roots[k++] = r;
        if (r && r->kind == WN_PRIM && r->prim->pcyl)  /* one of POV-Ray's objects */
            w->prims[r->prim->id]->pov_root = true;
        if (r && (r->kind == WN_DIFFERENCE || r->kind == WN_INTERSECTION))
            r->pov_root = true;
    }
    if (roots && k)
        w->root = k == 1 ? roots[0] : op_node(&b, WN_UNION, roots, k);
    csg_mem_free(mem, roots, (s->count ? s->count : 1) * sizeof *roots);
    if (w->root) {
        finish(&b, w->root);
        if (!b.oom)
            mark_touch(w, w->root, false);
    }
    split_apart(&b, w);
    if (!b.oom && mesh_world_finish(w, &b.err))
        b.oom = true;
    if (!roots || b.oom) {
        csg_world_free(w);
        return NULL;
    }
    *err = b.err;
    return w;
}

void csg_world_free(CsgWorld *w)
{
    if (!w)
        return;
    CsgMem *mem = w->arena.mem;
    csg_mem_free(mem, w->prims, w->capprims * sizeof *w->prims);
    csg_arena_fini(&w->arena);
    csg_mem_free(mem, w, sizeof *w);
}

CsgBox csg_world_bounds(const CsgWorld *w)
{
    return w->root ? w->root->box : box_empty();
}

/* ---- volume ------------------------------------------------------------------------------ */

static uint64_t xorshift(uint64_t *s)
{
    uint64_t x = *s;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    *s = x;
    return x * 2685821657736338717ull;
}

double csg_world_volume(const CsgWorld *w, uint64_t samples, uint64_t seed, double *err)
{
    *err = 0.0;
    if (!w->root)
        return 0.0;
    if ((w->root->kind == WN_PRIM || w->root->kind == WN_MESH) &&
        !isnan(w->root->prim->volume))
        return w->root->prim->volume;
    CsgBox b = w->root->box;
    double bv = 1.0;
    for (int i = 0; i < 3; i++) {
        double e = b.hi[i] - b.lo[i];
        if (!isfinite(e))
            return (double)NAN;
        bv *= e;
    }
    if (samples == 0 || !(bv > 0))
        return 0.0;
    uint64_t st = seed * 0x9E3779B97F4A7C15ull + 1, hits = 0;
    for (uint64_t k = 0; k < samples; k++) {
        double p[3];
        for (int i = 0; i < 3; i++)
            p[i] = b.lo[i] + (b.hi[i] - b.lo[i]) * (double)(xorshift(&st) >> 11) * 0x1p-53;
        hits += csg_world_inside(w, p);
    }
    double f = (double)hits / (double)samples;
    *err = bv * sqrt(f * (1 - f) / (double)samples);
    return bv * f;
}
