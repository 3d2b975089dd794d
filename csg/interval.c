/* interval.c - booleans on ray-interval lists (Roth 1982): union, intersection and
 * difference of sorted, disjoint lists, by merging.  The coincident-face rule: after each
 * operation, intervals and gaps shorter than CSG_EPS_SLIVER (relative) are removed, so flush
 * faces neither leave slivers of solid nor hairline cracks.  An operand's own sliver (a graze:
 * a box a ray only touches at an edge) is kept where POV-Ray shows it, see graze(). */
#include "kernel.h"

#include <math.h>

static inline bool tiny(double t0, double t1)
{
    /* the length test first: it is almost always false, and the infinite ends (whose
     * differences are infinite or NaN) need ruling out only when it holds */
    double s = fabs(t0) > 1.0 ? fabs(t0) : 1.0;
    return t1 - t0 <= CSG_EPS_SLIVER * s && !isinf(t0) && !isinf(t1);
}

/* Is x a graze: a primitive's interval of no length or a sliver's (a box a ray only touches
 * at an edge)?  Booleans produce none (emit drops them), so such an interval is an operand's
 * own, and POV-Ray shows it where the other operands allow: a union keeps it, an
 * intersection where the other operand holds it, a difference where no cutter meets it. */
static inline bool graze(const CsgInterval *x)
{
    return x->in.t == x->out.t || (x->in.t < x->out.t && tiny(x->in.t, x->out.t));
}

/* Does y hold x with more than a sliver to spare at both ends (a graze on y's boundary, as
 * where two solids only touch, is no volume: the coincident-face rule drops it)? */
static inline bool holds(const CsgInterval *y, const CsgInterval *x)
{
    return y->in.t < x->in.t && !tiny(y->in.t, x->in.t) && x->out.t < y->out.t &&
           !tiny(x->out.t, y->out.t);
}

/* Appends graze x to out[0..n) unless the last interval there reaches it.  Returns the new
 * count. */
static inline size_t keep_graze(CsgInterval *out, size_t n, const CsgInterval *x)
{
    if (n == 0 || x->in.t > out[n - 1].out.t)
        out[n++] = *x;
    return n;
}

/* Appends [*in, *outend] (flipped as asked) to out[0..n), merging with the last interval
 * across a tiny gap and dropping a sliver.  Returns the new count.  Ends are passed by
 * pointer and copied once: this is the inner loop of every boolean. */
static inline size_t emit(CsgInterval *out, size_t n, const CsgEnd *in, int fin,
                          const CsgEnd *outend, int fout)
{
    if (!(in->t < outend->t) || tiny(in->t, outend->t))
        return n;
    if (n > 0 && (in->t <= out[n - 1].out.t || tiny(out[n - 1].out.t, in->t))) {
        if (outend->t > out[n - 1].out.t) {
            out[n - 1].out = *outend;
            out[n - 1].out.flip ^= (uint8_t)fout;
        }
        return n;
    }
    out[n].in = *in;
    out[n].in.flip ^= (uint8_t)fin;
    out[n].out = *outend;
    out[n].out.flip ^= (uint8_t)fout;
    return n + 1;
}

size_t spans_union(const CsgSpans *a, const CsgSpans *b, CsgInterval *out)
{
    size_t i = 0, j = 0, n = 0;
    while (i < a->count || j < b->count) {
        const CsgInterval *x;
        if (j >= b->count || (i < a->count && a->items[i].in.t <= b->items[j].in.t))
            x = &a->items[i++];
        else
            x = &b->items[j++];
        if (graze(x)) {
            n = keep_graze(out, n, x);
            continue;
        }
        if (n > 0 && out[n - 1].in.t == x->in.t && graze(&out[n - 1]))
            n--;  /* a solid entered where a graze is: its entry, not the touch */
        n = emit(out, n, &x->in, 0, &x->out, 0);
    }
    return n;
}

size_t spans_intersection(const CsgSpans *a, const CsgSpans *b, CsgInterval *out)
{
    size_t i = 0, j = 0, n = 0;
    while (i < a->count && j < b->count) {
        const CsgInterval *x = &a->items[i], *y = &b->items[j];
        const CsgEnd *lo = x->in.t >= y->in.t ? &x->in : &y->in;
        const CsgEnd *hi = x->out.t <= y->out.t ? &x->out : &y->out;
        if (graze(x) && holds(y, x))  /* y holds it */
            n = keep_graze(out, n, x);
        else if (graze(y) && holds(x, y))
            n = keep_graze(out, n, y);
        else
            n = emit(out, n, lo, 0, hi, 0);
        if (x->out.t <= y->out.t)
            i++;
        else
            j++;
    }
    return n;
}

/* spans_difference for one cutting interval y (a cylinder through a solid): the loop below
 * with b's index either at y or past it, so the same emits in the same order. */
static size_t minus_one(const CsgSpans *a, const CsgInterval *y, CsgInterval *out)
{
    size_t n = 0, i = 0;
    for (; i < a->count; i++) {
        const CsgEnd *in = &a->items[i].in, *end = &a->items[i].out;
        if (graze(&a->items[i])) {  /* kept unless y meets it */
            if (y->in.t > end->t || y->out.t < in->t)
                n = keep_graze(out, n, &a->items[i]);
            continue;
        }
        if (y->out.t <= in->t)
            break;  /* y lies behind this interval and every later one */
        int fin = 0;
        if (y->in.t < end->t) {
            if (y->in.t > in->t)
                n = emit(out, n, in, 0, &y->in, 1);
            if (y->out.t > in->t) {
                in = &y->out;
                fin = 1;
            }
        }
        if (in->t < end->t)
            n = emit(out, n, in, fin, end, 0);
    }
    for (; i < a->count; i++)
        n = graze(&a->items[i]) ? keep_graze(out, n, &a->items[i])
                                : emit(out, n, &a->items[i].in, 0, &a->items[i].out, 0);
    return n;
}

/* a minus b: each interval of a, cut by the intervals of b that overlap it.  A cut's ends
 * are b's surfaces, flipped (the solid is on their outer side). */
size_t spans_difference(const CsgSpans *a, const CsgSpans *b, CsgInterval *out)
{
    if (b->count == 1)
        return minus_one(a, b->items, out);
    size_t j = 0, n = 0;
    for (size_t i = 0; i < a->count; i++) {
        const CsgEnd *in = &a->items[i].in, *end = &a->items[i].out;
        int fin = 0;
        if (graze(&a->items[i])) {  /* kept unless a cutter meets it */
            size_t k = j;
            while (k < b->count && b->items[k].out.t < in->t)
                k++;
            if (k == b->count || b->items[k].in.t > end->t)
                n = keep_graze(out, n, &a->items[i]);
            continue;
        }
        while (j < b->count && b->items[j].out.t <= in->t)
            j++;
        for (size_t k = j; k < b->count && b->items[k].in.t < end->t; k++) {
            const CsgInterval *y = &b->items[k];
            if (y->in.t > in->t)
                n = emit(out, n, in, fin, &y->in, 1);
            if (y->out.t > in->t) {
                in = &y->out;
                fin = 1;
            }
            if (!(in->t < end->t))
                break;
        }
        if (in->t < end->t)
            n = emit(out, n, in, fin, end, 0);
    }
    return n;
}

/* ---- boxes ------------------------------------------------------------------------------- */

CsgBox box_empty(void)
{
    CsgBox b;
    for (int i = 0; i < 3; i++) {
        b.lo[i] = CSG_INF;
        b.hi[i] = -CSG_INF;
    }
    return b;
}

CsgBox box_infinite(void)
{
    CsgBox b;
    for (int i = 0; i < 3; i++) {
        b.lo[i] = -CSG_INF;
        b.hi[i] = CSG_INF;
    }
    return b;
}

bool box_finite(const CsgBox *b)
{
    for (int i = 0; i < 3; i++)
        if (!isfinite(b->lo[i]) || !isfinite(b->hi[i]))
            return false;
    return true;
}

bool box_is_empty(const CsgBox *b)
{
    return !(b->lo[0] <= b->hi[0] && b->lo[1] <= b->hi[1] && b->lo[2] <= b->hi[2]);
}

void box_extend(CsgBox *b, const CsgBox *c)
{
    for (int i = 0; i < 3; i++) {
        if (c->lo[i] < b->lo[i]) b->lo[i] = c->lo[i];
        if (c->hi[i] > b->hi[i]) b->hi[i] = c->hi[i];
    }
}

void box_clip(CsgBox *b, const CsgBox *c)
{
    for (int i = 0; i < 3; i++) {
        if (c->lo[i] > b->lo[i]) b->lo[i] = c->lo[i];
        if (c->hi[i] < b->hi[i]) b->hi[i] = c->hi[i];
    }
}

/* The slab test for a ray parallel to some slab.  A ray lying in a slab's face plane gives
 * 0 * inf = NaN there; that side then does not constrain (written as comparisons: fmin and
 * fmax are library calls).  Other rays take the inline box_hit of kernel.h. */
bool box_hit_axial(const CsgBox *b, const KRay *r, double *t0, double *t1)
{
    double lo = -CSG_INF, hi = CSG_INF;
    for (int i = 0; i < 3; i++) {
        double a = (b->lo[i] - r->r.o[i]) * r->inv[i];
        double c = (b->hi[i] - r->r.o[i]) * r->inv[i];
        if (a != a)
            a = r->inv[i] > 0 ? -CSG_INF : CSG_INF;
        if (c != c)
            c = r->inv[i] > 0 ? CSG_INF : -CSG_INF;
        double mn = a < c ? a : c, mx = a < c ? c : a;
        lo = mn > lo ? mn : lo;
        hi = mx < hi ? mx : hi;
    }
    *t0 = lo;
    *t1 = hi;
    return lo <= hi;
}
