/* builtins.c - OpenSCAD 2021.01's builtin functions: maths in degrees with exact values at
 * multiples of 30 and 45 degrees, vectors, strings, search, lookup, rands with the same
 * random sequence as OpenSCAD (mt19937 into a uniform real distribution), and the type
 * tests.  Each function checks its arguments in OpenSCAD's order and warns in its words;
 * a bad call gives undef.  Arguments are taken by position, whatever their names. */
#include "interp.h"

#include <float.h>
#include <math.h>
#include <string.h>
#include <time.h>

#define SQRT3_4 0.86602540378443864676  /* sin 60 */
#define SQRT1_2 0.70710678118654752440  /* sin 45 */

static double deg2rad(double x) { return x * M_PI / 180.0; }
static double rad2deg(double x) { return x * 180.0 / M_PI; }

/* x reduced into [0, 360) */
static double reduce360(double x)
{
    if (!(x >= 0.0 && x < 360.0)) {
        x = fmod(x, 360.0);
        if (x < 0.0)
            x += 360.0;
    }
    return x;
}

double deg_sin(double x)
{
    if (!isfinite(x))
        return (double)NAN;
    x = reduce360(x);
    bool oppose = x >= 180.0;
    if (oppose)
        x -= 180.0;
    if (x > 90.0)
        x = 180.0 - x;
    if (x < 45.0)
        x = x == 30.0 ? 0.5 : sin(deg2rad(x));
    else if (x == 45.0)
        x = SQRT1_2;
    else if (x == 60.0)
        x = SQRT3_4;
    else
        x = cos(deg2rad(90.0 - x));
    return oppose ? -x : x;
}

double deg_cos(double x)
{
    if (!isfinite(x))
        return (double)NAN;
    x = reduce360(x);
    bool oppose = false;
    if (x >= 180.0) {
        x -= 180.0;
        oppose = true;
    }
    if (x > 90.0) {
        x = 180.0 - x;
        oppose = !oppose;
    }
    if (x > 45.0)
        x = x == 60.0 ? 0.5 : sin(deg2rad(90.0 - x));
    else if (x == 45.0)
        x = SQRT1_2;
    else if (x == 30.0)
        x = SQRT3_4;
    else
        x = cos(deg2rad(x));
    return oppose ? -x : x;
}

/* tan in degrees, as OpenSCAD: +inf at 90 and -inf at 270 (mod 360), exact at 0, 45 and
 * 60 (folded), libm elsewhere. */
static double deg_tan(double x)
{
    if (!isfinite(x))
        return (double)NAN;
    x = reduce360(x);
    if (x == 90.0)
        return (double)INFINITY;
    if (x == 270.0)
        return -(double)INFINITY;
    if (x >= 180.0)
        x -= 180.0;
    bool oppose = x > 90.0;
    if (oppose)
        x = 180.0 - x;
    double r = x == 0.0 ? 0.0 : x == 45.0 ? 1.0 : x == 60.0 ? sqrt(3.0) : tan(deg2rad(x));
    return oppose ? -r : r;
}

/* ---- arguments ----------------------------------------------------------------------------
 * A builtin reads its arguments one by one, each evaluated when first read, as OpenSCAD's
 * builtins do: the count is checked before anything is evaluated, and a bad first argument
 * can leave the others unevaluated (with their warnings and echoes). */

typedef struct Args {
    Lang *L;
    size_t n;              /* the number of arguments, known without evaluating them */
    Span call;
    CallArgs *c;           /* names, spans, and the values read so far */
    const ArgList *list;   /* the expressions; NULL when c's values are all evaluated */
    Env *env;              /* where they are evaluated */
} Args;

/* A slot the evaluator left unread holds this non-value type. */
static bool unread(Value v) { return v.type == OBJ_ENV; }

/* Argument i (i < a->n), evaluated now if it was not yet; borrowed from a. */
static Value arg(Args *a, size_t i)
{
    if (a->list && unread(a->c->vals[i]))
        a->c->vals[i] = eval_expr(a->L, a->list->items[i].expr, a->env);
    return a->c->vals[i];
}

/* Argument i evaluated once more (OpenSCAD's lookup() re-reads its key for its warning). */
static Value reread(Args *a, size_t i)
{
    if (a->list && !unread(a->c->vals[i])) {
        Value v = eval_expr(a->L, a->list->items[i].expr, a->env);
        val_release(a->L, a->c->vals[i]);
        a->c->vals[i] = v;
    }
    return arg(a, i);
}

/* ---- argument helpers -------------------------------------------------------------------- */

/* OpenSCAD's two stock complaints about a call; both give undef. */
static Value bad_count(Lang *L, Args *a, const char *name)
{
    warn(L, a->call, "%s() number of parameters does not match", name);
    return val_undef();
}

static Value bad_arg(Lang *L, Args *a, const char *name)
{
    warn(L, a->call, "%s() parameter could not be converted", name);
    return val_undef();
}

static bool num_arg(Args *a, size_t i, double *out)
{
    if (i >= a->n || arg(a, i).type != VAL_NUM)
        return false;
    *out = arg(a, i).u.n;
    return true;
}

/* An argument as OpenSCAD's toDouble() reads it: a number, or 0 for anything else. */
static double to_double(Value v) { return v.type == VAL_NUM ? v.u.n : 0.0; }

/* d cut to a signed 32-bit integer as a plain C conversion does it on x86-64: truncated,
 * and INT32_MIN for nan, infinities and values out of range. */
static int32_t to_int32(double d)
{
    return d > -2147483649.0 && d < 2147483648.0 ? (int32_t)d : INT32_MIN;
}

/* d cut to unsigned 32 bits the same way: through a 64-bit truncation, so -1 gives
 * 4294967295, and nan, infinities and huge values give 0. */
static uint32_t to_uint32(double d)
{
    int64_t w = d > -9.2e18 && d < 9.2e18 ? (int64_t)d : INT64_MIN;
    return (uint32_t)(uint64_t)w;
}

/* The text of v as echo prints it, for a message. */
static void echo_text(Lang *L, Value v, char *out, size_t n)
{
    Buf b;
    buf_init(&b, L);
    val_print(&b, v, true);
    snprintf(out, n, "%s", b.p ? b.p : "");
    buf_fini(&b);
}

/* ---- numbers ----------------------------------------------------------------------------- */

typedef double (*Fn1)(double);
typedef double (*Fn2)(double, double);

static double f_abs(double x) { return fabs(x); }
static double f_sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }
static double f_asin(double x) { return rad2deg(asin(x)); }
static double f_acos(double x) { return rad2deg(acos(x)); }
static double f_atan(double x) { return rad2deg(atan(x)); }
static double f_atan2(double y, double x) { return rad2deg(atan2(y, x)); }

/* A function of one number. */
static Value math1(Lang *L, Args *a, const char *name, Fn1 f)
{
    if (a->n != 1)
        return bad_count(L, a, name);
    if (arg(a, 0).type != VAL_NUM)
        return bad_arg(L, a, name);
    return val_num(f(arg(a, 0).u.n));
}

/* A function of two numbers. */
static Value math2(Lang *L, Args *a, const char *name, Fn2 f)
{
    if (a->n != 2)
        return bad_count(L, a, name);
    double x, y;
    arg(a, 0);  /* both are read before either is checked */
    arg(a, 1);
    if (!num_arg(a, 0, &x) || !num_arg(a, 1, &y))
        return bad_arg(L, a, name);
    return val_num(f(x, y));
}

/* log(x) is base 10; log(b, x) base b. */
static Value f_log(Lang *L, Args *a)
{
    if (a->n != 1 && a->n != 2)
        return bad_count(L, a, "log");
    double b, x;
    if (a->n == 1)
        return num_arg(a, 0, &x) ? val_num(log10(x)) : bad_arg(L, a, "log");
    if (!num_arg(a, 0, &b) || !num_arg(a, 1, &x))
        return bad_arg(L, a, "log");
    return val_num(log(x) / log(b));
}

/* ---- rands -------------------------------------------------------------------------------- */

/* ---- rands: std::mt19937 and libstdc++'s uniform_real_distribution --------------------- */

typedef struct Mt { uint32_t s[624]; int i; } Mt;

static void mt_seed(Mt *m, uint32_t seed)
{
    m->s[0] = seed;
    for (int i = 1; i < 624; i++)
        m->s[i] = 1812433253u * (m->s[i - 1] ^ (m->s[i - 1] >> 30)) + (uint32_t)i;
    m->i = 624;
}

static uint32_t mt_next(Mt *m)
{
    if (m->i >= 624) {
        for (int k = 0; k < 624; k++) {
            uint32_t y = (m->s[k] & 0x80000000u) | (m->s[(k + 1) % 624] & 0x7fffffffu);
            m->s[k] = m->s[(k + 397) % 624] ^ (y >> 1) ^ ((y & 1u) ? 0x9908b0dfu : 0u);
        }
        m->i = 0;
    }
    uint32_t y = m->s[m->i++];
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c5680u;
    y ^= (y << 15) & 0xefc60000u;
    y ^= y >> 18;
    return y;
}

/* generate_canonical<double, 53>: two 32-bit draws make one double in [0, 1). */
static double mt_canonical(Mt *m)
{
    double lo = (double)mt_next(m);
    double hi = (double)mt_next(m);
    double r = (lo + hi * 4294967296.0) / 18446744073709551616.0;
    return r >= 1.0 ? nextafter(1.0, 0.0) : r;
}

/* The generator seed OpenSCAD makes of a number: the value as a rational modulo the prime
 * 2^31 - 1 (so 0.5 maps to 2^30, the inverse of 2), negated for a negative number and cut
 * to 32 bits; inf gives 314159 and nan 0. */
static uint32_t seed_of(double v)
{
    const uint64_t p = 2147483647u;
    if (isnan(v))
        return 0;
    if (isinf(v))
        return v > 0 ? 314159u : 0u - 314159u;
    int e;
    double m = frexp(fabs(v), &e);                  /* |v| = m * 2^e, 0.5 <= m < 1 */
    uint64_t mant = (uint64_t)ldexp(m, 53) % p;     /* |v| = mant * 2^(e - 53) (mod p) */
    int k = (e - 53) % 31;                          /* 2^31 = 1 (mod p) */
    if (k < 0)
        k += 31;
    uint32_t h = (uint32_t)((mant << k) % p);
    return v < 0 ? 0u - h : h;
}

/* A bound that is not finite is replaced by half the largest double, with OpenSCAD's two
 * warnings (the second without a place). */
static double finite_bound(Lang *L, Args *a, double x, bool is_max)
{
    if (isfinite(x))
        return x;
    warn(L, a->call, "rands() range %s cannot be infinite", is_max ? "max" : "min");
    x = is_max ? DBL_MAX / 2 : -DBL_MAX / 2;
    warn(L, (Span){0}, "resetting to %f", x);
    return x;
}

static Value f_rands(Lang *L, Args *a)
{
    if (a->n != 3 && a->n != 4)
        return bad_count(L, a, "rands");
    double lo, hi, n, seed = 0;
    if (!num_arg(a, 0, &lo))
        return val_undef();
    lo = finite_bound(L, a, lo, false);
    if (!num_arg(a, 1, &hi))
        return val_undef();
    hi = finite_bound(L, a, hi, true);
    if (hi < lo) {  /* OpenSCAD orders the bounds */
        double t = lo;
        lo = hi;
        hi = t;
    }
    if (!num_arg(a, 2, &n))
        return val_undef();
    n = fabs(n);
    if (!isfinite(n)) {
        warn(L, a->call, "rands() cannot create an infinite number of results");
        warn(L, (Span){0}, "resetting number of results to 1");
        n = 1;
    }
    if (a->n == 4 && !num_arg(a, 3, &seed))
        return val_undef();
    if (n > 1e8) {  /* qcsg's own limit: OpenSCAD would try and run out of memory */
        warn(L, a->call, "rands() count %.0f is too large", n);
        return val_undef();
    }
    Mt m;
    if (a->n == 4) {
        mt_seed(&m, seed_of(seed));
    } else {
        L->rand_state = L->rand_state * 6364136223846793005ull + 1442695040888963407ull;
        mt_seed(&m, (uint32_t)(L->rand_state >> 32) ^ (uint32_t)time(NULL));
    }
    size_t count = (size_t)n;
    Value r = val_vec(L, count);
    for (size_t i = 0; i < count; i++)
        vec_push(L, r.u.v, val_num(mt_canonical(&m) * (hi - lo) + lo));
    return r;
}

/* ---- min and max ------------------------------------------------------------------------- */

/* How min() and max() order the elements of one vector: -1 for x < y, 1 for y < x, 0 for
 * neither.  Numbers, strings and bools compare; vectors element by element, the first
 * ordered pair deciding; values of different types are neither, and a pair of different
 * types ends a vector's comparison.  Each pair is compared once (asking "<" both ways at
 * every level doubled the time per level of nesting). */
static int value_order(Value x, Value y)
{
    if (x.type != y.type)
        return 0;
    switch (x.type) {
    case VAL_NUM: case VAL_BOOL: case VAL_STR: return val_order_scalar(x, y);
    case VAL_VEC: {
        const Vec *p = x.u.v, *q = y.u.v;
        for (size_t i = 0; i < p->count && i < q->count; i++) {
            if (p->items[i].type != q->items[i].type)
                return 0;  /* a pair of different types ends the comparison */
            int o = value_order(p->items[i], q->items[i]);
            if (o)
                return o;
        }
        return p->count < q->count ? -1 : q->count < p->count;
    }
    default: return 0;
    }
}

static bool value_less(Value x, Value y) { return value_order(x, y) < 0; }

/* min(v) / max(v) of one vector's elements, or of several numbers. */
static Value f_minmax(Lang *L, Args *a, bool is_max)
{
    const char *name = is_max ? "max" : "min";
    if (a->n == 0)
        return bad_count(L, a, name);
    Value v0 = arg(a, 0);
    if (a->n == 1 && v0.type == VAL_VEC) {
        const Vec *v = v0.u.v;
        if (!v->count)
            return bad_arg(L, a, name);
        Value best = v->items[0];
        for (size_t i = 1; i < v->count; i++)
            if (is_max ? value_less(best, v->items[i]) : value_less(v->items[i], best))
                best = v->items[i];
        return val_retain(best);
    }
    if (v0.type != VAL_NUM)
        return bad_arg(L, a, name);
    double best = v0.u.n;
    for (size_t i = 1; i < a->n; i++) {
        if (arg(a, i).type != VAL_NUM)
            return bad_arg(L, a, name);
        double x = arg(a, i).u.n;
        if (is_max ? x > best : x < best)
            best = x;
    }
    return val_num(best);
}

/* ---- vectors ----------------------------------------------------------------------------- */

static Value f_norm(Lang *L, Args *a)
{
    if (a->n != 1)
        return bad_count(L, a, "norm");
    if (arg(a, 0).type != VAL_VEC)  /* silently undef, as OpenSCAD */
        return val_undef();
    const Vec *v = arg(a, 0).u.v;
    double s = 0.0;
    for (size_t i = 0; i < v->count; i++) {
        if (v->items[i].type != VAL_NUM) {
            warn(L, a->call, "Incorrect arguments to norm()");
            return val_undef();
        }
        s += v->items[i].u.n * v->items[i].u.n;
    }
    return val_num(sqrt(s));
}

/* Checks one element of a cross() operand: a finite number. */
static bool cross_elem(Lang *L, Args *a, Value v, double *out)
{
    const char *why = v.type != VAL_NUM ? "" : isnan(v.u.n) ? " (NaN)"
                      : isinf(v.u.n) ? " (INF)" : NULL;
    if (why) {
        warn(L, a->call, "Invalid value%s in parameter vector for cross()", why);
        return false;
    }
    *out = v.u.n;
    return true;
}

/* cross(a, b): 3D vectors give a vector, 2D ones the z of the product. */
static Value f_cross(Lang *L, Args *a)
{
    if (a->n != 2) {
        warn(L, a->call, "Invalid number of parameters for cross()");
        return val_undef();
    }
    Value v0 = arg(a, 0), v1 = arg(a, 1);  /* both are read before either is checked */
    if (v0.type != VAL_VEC || v1.type != VAL_VEC) {
        warn(L, a->call, "Invalid type of parameters for cross()");
        return val_undef();
    }
    const Vec *x = v0.u.v, *y = v1.u.v;
    if (x->count == 2 && y->count == 2)  /* OpenSCAD reads these without checks */
        return val_num(to_double(x->items[0]) * to_double(y->items[1]) -
                       to_double(x->items[1]) * to_double(y->items[0]));
    if (x->count != 3 || y->count != 3) {
        warn(L, a->call, "Invalid vector size of parameter for cross()");
        return val_undef();
    }
    double p[3], q[3];
    for (size_t i = 0; i < 3; i++)
        if (!cross_elem(L, a, x->items[i], &p[i]) || !cross_elem(L, a, y->items[i], &q[i]))
            return val_undef();
    Value r = val_vec(L, 3);
    vec_push(L, r.u.v, val_num(p[1] * q[2] - p[2] * q[1]));
    vec_push(L, r.u.v, val_num(p[2] * q[0] - p[0] * q[2]));
    vec_push(L, r.u.v, val_num(p[0] * q[1] - p[1] * q[0]));
    return r;
}

static Value f_len(Lang *L, Args *a)
{
    if (a->n != 1)
        return bad_count(L, a, "len");
    Value v = arg(a, 0);
    if (v.type == VAL_VEC)
        return val_num((double)v.u.v->count);
    if (v.type == VAL_STR)
        return val_num((double)utf8_count(v.u.s->s, v.u.s->len));
    return bad_arg(L, a, "len");
}

/* concat(...): vectors are spliced, anything else is appended as one element. */
static Value f_concat(Lang *L, Args *a)
{
    size_t n = 0;
    for (size_t i = 0; i < a->n; i++)
        n += arg(a, i).type == VAL_VEC ? arg(a, i).u.v->count : 1;
    Value r = val_vec(L, n);
    for (size_t i = 0; i < a->n; i++) {
        Value v = arg(a, i);
        if (v.type == VAL_VEC)
            for (size_t j = 0; j < v.u.v->count; j++)
                vec_push(L, r.u.v, val_retain(v.u.v->items[j]));
        else
            vec_push(L, r.u.v, val_retain(v));
    }
    return r;
}

/* Is e a [key, value] pair of numbers? */
static bool num_pair(Value e, double *k, double *v)
{
    if (e.type != VAL_VEC || e.u.v->count != 2 || e.u.v->items[0].type != VAL_NUM ||
        e.u.v->items[1].type != VAL_NUM)
        return false;
    *k = e.u.v->items[0].u.n;
    *v = e.u.v->items[1].u.n;
    return true;
}

/* lookup(key, [[k, v], ...]): linear interpolation between the nearest keys below and
 * above, clamped at the ends.  The first pair must be valid; later bad entries are passed
 * over.  Ties and the blend follow OpenSCAD, down to the rounding. */
static Value f_lookup(Lang *L, Args *a)
{
    if (a->n != 2)
        return bad_count(L, a, "lookup");
    double key;
    if (!num_arg(a, 0, &key) || !isfinite(key)) {
        char t[200];
        echo_text(L, reread(a, 0), t, sizeof t);
        warn(L, a->call, "lookup(%s, ...) first argument is not a number", t);
        return val_undef();
    }
    Value tab = arg(a, 1);
    double lo_k, lo_v, hi_k, hi_v, k, v;
    if (tab.type != VAL_VEC || !tab.u.v->count || !num_pair(tab.u.v->items[0], &lo_k, &lo_v))
        return val_undef();
    hi_k = lo_k;
    hi_v = lo_v;
    for (size_t i = 1; i < tab.u.v->count; i++) {
        if (!num_pair(tab.u.v->items[i], &k, &v))
            continue;
        if (k <= key && (k > lo_k || lo_k > key)) {
            lo_k = k;
            lo_v = v;
        }
        if (k >= key && (k < hi_k || hi_k < key)) {
            hi_k = k;
            hi_v = v;
        }
    }
    if (key <= lo_k)
        return val_num(hi_v);
    if (key >= hi_k)
        return val_num(lo_v);
    double t = (key - lo_k) / (hi_k - lo_k);
    return val_num((1 - t) * lo_v + t * hi_v);
}

/* ---- search ------------------------------------------------------------------------------
 * search(needle, haystack, num_returns = 1, index_col = 0) returns indices into haystack.
 * num_returns 0 means all matches; with 1, each found match is returned bare.  The forms
 * differ in detail (OpenSCAD 2021.01's rules, reproduced case by case):
 *   number:            a flat list of the matching indices;
 *   string in string:  per character, matches of that character;
 *   string in vector:  per character, entries whose column index_col starts with it
 *                      (every entry must have that column, else a warning and []);
 *   vector:            per element, entries equal to it (or whose column equals it). */

/* The number of entries of a haystack: a vector's elements, none for anything else. */
static size_t vec_len_of(Value v) { return v.type == VAL_VEC ? v.u.v->count : 0; }

typedef struct Hits { Vec *out; uint32_t max; size_t found; } Hits;

/* Records match j; returns true when the caller should stop looking. */
static bool hit(Lang *L, Hits *h, Vec *list, size_t j)
{
    h->found++;
    if (h->max == 1) {
        vec_push(L, h->out, val_num((double)j));
        return true;
    }
    vec_push(L, list, val_num((double)j));
    return h->max > 1 && h->found >= h->max;
}

/* Does haystack entry e match v (by column col of a vector entry, or whole at col 0)? */
static bool entry_matches(Value e, Value v, uint32_t col)
{
    if (col == 0 && val_equal(e, v))
        return true;
    return e.type == VAL_VEC && col < e.u.v->count && val_equal(e.u.v->items[col], v);
}

/* The byte length of the UTF-8 character at s (at least 1). */
static size_t char_len(const char *s, size_t n)
{
    size_t j = 1;
    while (j < n && ((unsigned char)s[j] & 0xC0) == 0x80)
        j++;
    return j;
}

/* The first code point of s, 0 for "". */
static unsigned long first_cp(const char *s)
{
    const unsigned char *p = (const unsigned char *)s;
    unsigned long cp = p[0];
    int extra = cp >= 0xF0 ? 3 : cp >= 0xE0 ? 2 : cp >= 0xC0 ? 1 : 0;
    if (extra)
        cp &= 0x3Fu >> extra;
    for (int i = 1; i <= extra && p[i]; i++)
        cp = (cp << 6) | (p[i] & 0x3F);
    return cp;
}

static Value search_number(Lang *L, Value needle, Value hay, uint32_t max, uint32_t col)
{
    Value r = val_vec(L, 0);
    size_t n = vec_len_of(hay), found = 0;
    for (size_t j = 0; j < n; j++)
        if (entry_matches(hay.u.v->items[j], needle, col)) {
            vec_push(L, r.u.v, val_num((double)j));
            if (max && ++found >= max)
                break;
        }
    return r;
}

/* Each character of needle among the characters of hay. */
static Value search_string_string(Lang *L, const Str *needle, const Str *hay, uint32_t max)
{
    Value r = val_vec(L, 0);
    for (size_t i = 0; i < needle->len; i += char_len(needle->s + i, needle->len - i)) {
        size_t cl = char_len(needle->s + i, needle->len - i);
        Hits h = {r.u.v, max, 0};
        Value list = val_vec(L, 0);
        size_t j = 0;
        for (size_t k = 0; k < hay->len; j++) {
            size_t hl = char_len(hay->s + k, hay->len - k);
            if (hl == cl && !memcmp(hay->s + k, needle->s + i, cl) && hit(L, &h, list.u.v, j))
                break;
            k += hl;
        }
        if (max != 1)
            vec_push(L, r.u.v, list);
        else
            val_release(L, list);
    }
    return r;
}

/* Each character of needle against the first character of column col of each entry. */
static Value search_string_table(Lang *L, const Str *needle, Value hay, uint32_t max,
                                 uint32_t col, Span sp)
{
    Value r = val_vec(L, 0);
    size_t n = vec_len_of(hay);
    for (size_t i = 0; i < needle->len; i += char_len(needle->s + i, needle->len - i)) {
        Hits h = {r.u.v, max, 0};
        Value list = val_vec(L, 0);
        unsigned long want = first_cp(needle->s + i);
        for (size_t j = 0; j < n; j++) {
            Value e = hay.u.v->items[j];
            if (e.type != VAL_VEC || e.u.v->count <= col) {
                char t[200];
                echo_text(L, e, t, sizeof t);
                warn(L, sp, "Invalid entry in search vector at index %zu, required number of "
                     "values in the entry: %u. Invalid entry: %s", j, col + 1u, t);
                val_release(L, list);
                val_release(L, r);
                return val_vec(L, 0);
            }
            Buf b;
            buf_init(&b, L);
            buf_add(&b, "", 0);
            val_print(&b, e.u.v->items[col], false);
            bool same = b.len && first_cp(b.p) == want;
            buf_fini(&b);
            if (same && hit(L, &h, list.u.v, j))
                break;
        }
        if (!h.found) {
            char t[8];
            size_t cl = char_len(needle->s + i, needle->len - i);
            snprintf(t, sizeof t, "%.*s", (int)cl, needle->s + i);
            warn(L, sp, "search term not found: \"%s\"", t);
        }
        if (max != 1)
            vec_push(L, r.u.v, list);
        else
            val_release(L, list);
    }
    return r;
}

/* Each element of needle as a whole value; a term not found gives [] with num_returns 1. */
static Value search_vector(Lang *L, const Vec *needle, Value hay, uint32_t max, uint32_t col)
{
    Value r = val_vec(L, needle->count);
    size_t n = vec_len_of(hay);
    for (size_t i = 0; i < needle->count; i++) {
        Hits h = {r.u.v, max, 0};
        Value list = val_vec(L, 0);
        for (size_t j = 0; j < n; j++)
            if (entry_matches(hay.u.v->items[j], needle->items[i], col) &&
                hit(L, &h, list.u.v, j))
                break;
        if (max != 1 || !h.found)
            vec_push(L, r.u.v, list);
        else
            val_release(L, list);
    }
    return r;
}

static Value f_search(Lang *L, Args *a)
{
    if (a->n < 2)  /* extra arguments are ignored */
        return bad_count(L, a, "search");
    Value needle = arg(a, 0), hay = arg(a, 1);  /* a fifth argument is never read */
    uint32_t max = a->n > 2 ? to_uint32(to_double(arg(a, 2))) : 1;
    uint32_t col = a->n > 3 ? to_uint32(to_double(arg(a, 3))) : 0;
    switch (needle.type) {
    case VAL_NUM:
        return search_number(L, needle, hay, max, col);
    case VAL_STR:
        if (hay.type == VAL_STR)
            return search_string_string(L, needle.u.s, hay.u.s, max);
        return search_string_table(L, needle.u.s, hay, max, col, a->call);
    case VAL_VEC:
        return search_vector(L, needle.u.v, hay, max, col);
    default:
        return val_undef();
    }
}

/* ---- strings ----------------------------------------------------------------------------- */

static Value f_str(Lang *L, Args *a)
{
    Buf b;
    buf_init(&b, L);
    buf_add(&b, "", 0);
    for (size_t i = 0; i < a->n; i++)
        val_print(&b, arg(a, i), false);
    Value r = val_str(L, b.p, b.len);
    buf_fini(&b);
    return r;
}

/* Appends code point cp as UTF-8; nothing for 0, surrogates and values past U+10FFFF. */
static void put_cp(Buf *b, double d)
{
    if (!(d >= 1 && d < 0x110000) || (d >= 0xD800 && d < 0xE000))
        return;
    unsigned long cp = (unsigned long)d;
    char t[4];
    size_t n = 0;
    if (cp < 0x80) {
        t[n++] = (char)cp;
    } else if (cp < 0x800) {
        t[n++] = (char)(0xC0 | (cp >> 6));
        t[n++] = (char)(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        t[n++] = (char)(0xE0 | (cp >> 12));
        t[n++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        t[n++] = (char)(0x80 | (cp & 0x3F));
    } else {
        t[n++] = (char)(0xF0 | (cp >> 18));
        t[n++] = (char)(0x80 | ((cp >> 12) & 0x3F));
        t[n++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        t[n++] = (char)(0x80 | (cp & 0x3F));
    }
    buf_add(b, t, n);
}

enum { CHR_MAX_RANGE = 10000 };  /* OpenSCAD: chr() of a range takes at most 9,999 */

/* chr of numbers, of vectors (recursively) and of ranges; other values give nothing. */
static void chr_add(Lang *L, Buf *b, Value v)
{
    if (v.type == VAL_NUM) {
        put_cp(b, v.u.n);
    } else if (v.type == VAL_VEC) {
        for (size_t i = 0; i < v.u.v->count; i++)
            chr_add(L, b, v.u.v->items[i]);
    } else if (v.type == VAL_RANGE) {
        const Range *r = v.u.r;
        size_t n = range_count(r);
        if (n == SIZE_MAX || n >= CHR_MAX_RANGE) {
            warn(L, (Span){0}, "Bad range parameter in for statement: too many elements (%zu).",
                 n == SIZE_MAX ? (size_t)UINT32_MAX : n);
            return;
        }
        for (size_t i = 0; i < n; i++)
            put_cp(b, i ? r->begin + (double)i * r->step : r->begin);
    }
}

static Value f_chr(Lang *L, Args *a)
{
    Buf b;
    buf_init(&b, L);
    buf_add(&b, "", 0);
    for (size_t i = 0; i < a->n; i++)
        chr_add(L, &b, arg(a, i));
    Value r = val_str(L, b.p, b.len);
    buf_fini(&b);
    return r;
}

/* ord(s): the code point of the first character; OpenSCAD is silent for ord(). */
static Value f_ord(Lang *L, Args *a)
{
    if (a->n == 0)
        return val_undef();
    if (a->n > 1) {
        warn(L, a->call, "ord() called with %zu arguments, only 1 argument expected", a->n);
        return val_undef();
    }
    Value v = arg(a, 0);
    if (v.type != VAL_STR) {
        char t[200];
        echo_text(L, v, t, sizeof t);
        warn(L, a->call, "ord() argument %s is not of type string", t);
        return val_undef();
    }
    if (v.u.s->len == 0)
        return val_undef();
    return val_num((double)first_cp(v.u.s->s));
}

/* ---- the module stack and the version ---------------------------------------------------- */

/* parent_module(n = 1): the name of the user module n levels up the call stack (0: the
 * current one).  The index is cut to an int as OpenSCAD does, so nan and inf are
 * INT_MIN; a non-number gives undef without a word. */
static Value f_parent_module(Lang *L, Args *a, Env *env)
{
    if (a->n > 1)
        return bad_count(L, a, "parent_module");
    int32_t n = 1;
    if (a->n == 1) {
        if (arg(a, 0).type != VAL_NUM)
            return val_undef();
        n = to_int32(arg(a, 0).u.n);
    }
    if (n < 0) {
        warn(L, a->call, "Negative parent module index (%d) not allowed", (int)n);
        return val_undef();
    }
    int32_t k = 0;
    for (Env *e = env; e; e = e->dyn)
        if (e->is_module && k++ == n)
            return val_str(L, e->module_name->name, e->module_name->len);
    warn(L, a->call, "Parent module index (%d) greater than the number of modules on the "
         "stack", (int)n);
    return val_undef();
}

static Value f_version(Lang *L)
{
    Value r = val_vec(L, 3);
    vec_push(L, r.u.v, val_num(2021));
    vec_push(L, r.u.v, val_num(1));
    vec_push(L, r.u.v, val_num(0));
    return r;
}

/* version_num() is 20210100; version_num([y, m, d]) (d may be left out) computes
 * y * 10000 + m * 100 + d from any numbers, as OpenSCAD does; anything else is undef. */
static Value f_version_num(Args *a)
{
    if (a->n == 0)
        return val_num(20210100);
    Value v = arg(a, 0);
    if (v.type != VAL_VEC || v.u.v->count < 2 || v.u.v->count > 3)
        return val_undef();
    double part[3] = {0, 0, 0};
    for (size_t i = 0; i < v.u.v->count; i++) {
        if (v.u.v->items[i].type != VAL_NUM)
            return val_undef();  /* OpenSCAD reads garbage here */
        part[i] = v.u.v->items[i].u.n;
    }
    return val_num(part[0] * 10000 + part[1] * 100 + part[2]);
}

/* ---- type tests -------------------------------------------------------------------------- */

/* is_<type>(x): exactly one argument; is_num is false for nan.  is_undef(name) looks the
 * name up without warning, as OpenSCAD does, so it can test whether a variable is set. */
static Value type_test(Lang *L, Args *a, const char *name, ValType t)
{
    if (a->n != 1)
        return bad_count(L, a, name);
    if (t == VAL_UNDEF && a->list && a->list->items[0].expr->kind == EX_VAR) {
        Binding *b = env_lookup(a->env, a->list->items[0].expr->u.var);
        return val_bool(!b || b->v.type == VAL_UNDEF);
    }
    Value v = arg(a, 0);
    return val_bool(v.type == t && !(t == VAL_NUM && isnan(v.u.n)));
}

/* ---- dispatch ---------------------------------------------------------------------------- */

typedef enum {
    B_MATH1, B_MATH2, B_LOG, B_RANDS, B_MIN, B_MAX, B_NORM, B_CROSS, B_LEN, B_CONCAT,
    B_LOOKUP, B_SEARCH, B_STR, B_CHR, B_ORD, B_VERSION, B_VERSION_NUM, B_PARENT, B_IS,
    B_QUERY
} BuiltinKind;

static const struct Builtin {
    const char *name;
    BuiltinKind kind;
    Fn1 f1;
    Fn2 f2;
    ValType type;         /* B_IS */
} builtins[] = {
    {"abs", B_MATH1, f_abs, NULL, 0}, {"sign", B_MATH1, f_sign, NULL, 0},
    {"sin", B_MATH1, deg_sin, NULL, 0}, {"cos", B_MATH1, deg_cos, NULL, 0},
    {"tan", B_MATH1, deg_tan, NULL, 0}, {"asin", B_MATH1, f_asin, NULL, 0},
    {"acos", B_MATH1, f_acos, NULL, 0}, {"atan", B_MATH1, f_atan, NULL, 0},
    {"floor", B_MATH1, floor, NULL, 0}, {"ceil", B_MATH1, ceil, NULL, 0},
    {"round", B_MATH1, round, NULL, 0}, {"sqrt", B_MATH1, sqrt, NULL, 0},
    {"exp", B_MATH1, exp, NULL, 0}, {"ln", B_MATH1, log, NULL, 0},
    {"atan2", B_MATH2, NULL, f_atan2, 0}, {"pow", B_MATH2, NULL, pow, 0},
    {"log", B_LOG, NULL, NULL, 0}, {"rands", B_RANDS, NULL, NULL, 0},
    {"min", B_MIN, NULL, NULL, 0}, {"max", B_MAX, NULL, NULL, 0},
    {"norm", B_NORM, NULL, NULL, 0}, {"cross", B_CROSS, NULL, NULL, 0},
    {"len", B_LEN, NULL, NULL, 0}, {"concat", B_CONCAT, NULL, NULL, 0},
    {"lookup", B_LOOKUP, NULL, NULL, 0}, {"search", B_SEARCH, NULL, NULL, 0},
    {"str", B_STR, NULL, NULL, 0}, {"chr", B_CHR, NULL, NULL, 0},
    {"ord", B_ORD, NULL, NULL, 0}, {"version", B_VERSION, NULL, NULL, 0},
    {"version_num", B_VERSION_NUM, NULL, NULL, 0},
    {"parent_module", B_PARENT, NULL, NULL, 0},
    {"is_undef", B_IS, NULL, NULL, VAL_UNDEF}, {"is_bool", B_IS, NULL, NULL, VAL_BOOL},
    {"is_num", B_IS, NULL, NULL, VAL_NUM}, {"is_string", B_IS, NULL, NULL, VAL_STR},
    {"is_list", B_IS, NULL, NULL, VAL_VEC}, {"is_function", B_IS, NULL, NULL, VAL_FUNC},
    /* qcsg's geometry queries (query.c) */
    {"bbox", B_QUERY, NULL, NULL, 0}, {"inside", B_QUERY, NULL, NULL, 0},
    {"ray_hit", B_QUERY, NULL, NULL, 0}, {"volume", B_QUERY, NULL, NULL, 0},
};

enum { QUERY_MAX_ARGS = 3 };

static Value query(Lang *L, const struct Builtin *f, Args *a, Env *env)
{
    Value v[QUERY_MAX_ARGS];
    size_t n = a->n < QUERY_MAX_ARGS ? a->n : QUERY_MAX_ARGS;
    for (size_t i = 0; i < n; i++)
        v[i] = arg(a, i);
    return geometry_query(L, f->name, v, n, env, a->call);
}

static Value call_builtin(Lang *L, const struct Builtin *f, Args *a, Env *env)
{
    switch (f->kind) {
    case B_MATH1: return math1(L, a, f->name, f->f1);
    case B_MATH2: return math2(L, a, f->name, f->f2);
    case B_LOG: return f_log(L, a);
    case B_RANDS: return f_rands(L, a);
    case B_MIN: return f_minmax(L, a, false);
    case B_MAX: return f_minmax(L, a, true);
    case B_NORM: return f_norm(L, a);
    case B_CROSS: return f_cross(L, a);
    case B_LEN: return f_len(L, a);
    case B_CONCAT: return f_concat(L, a);
    case B_LOOKUP: return f_lookup(L, a);
    case B_SEARCH: return f_search(L, a);
    case B_STR: return f_str(L, a);
    case B_CHR: return f_chr(L, a);
    case B_ORD: return f_ord(L, a);
    case B_VERSION: return f_version(L);
    case B_VERSION_NUM: return f_version_num(a);
    case B_PARENT: return f_parent_module(L, a, env);
    case B_IS: return type_test(L, a, f->name, f->type);
    case B_QUERY: return query(L, f, a, env);
    }
    return val_undef();
}

static const struct Builtin *find_builtin(const Atom *name)
{
    for (size_t i = 0; i < sizeof builtins / sizeof builtins[0]; i++)
        if (!strcmp(name->name, builtins[i].name))
            return &builtins[i];
    return NULL;
}

/* With c == NULL this only tells whether the builtin exists (*out is left alone). */
bool builtin_call(Lang *L, const Atom *name, CallArgs *c, Env *env, Value *out)
{
    const struct Builtin *f = find_builtin(name);
    if (f && c) {
        Args a = {L, c->count, c->call, c, NULL, env};
        *out = call_builtin(L, f, &a, env);
    }
    return f != NULL;
}

/* Calls builtin name with the arguments in c unread: each is evaluated (its expression
 * from args, in env) when the builtin first reads it.  Returns false if there is no such
 * builtin.  (The evaluator declares this itself: interp.h does not yet.) */
bool builtin_call_lazy(Lang *L, const Atom *name, CallArgs *c, const ArgList *args, Env *env,
                       Value *out);
bool builtin_call_lazy(Lang *L, const Atom *name, CallArgs *c, const ArgList *args, Env *env,
                       Value *out)
{
    const struct Builtin *f = find_builtin(name);
    if (!f)
        return false;
    Args a = {L, c->count, c->call, c, args, env};
    *out = call_builtin(L, f, &a, env);
    return true;
}
