/* builtins.c - OpenSCAD 2021.01's builtin functions (src/func.cc): maths in degrees with exact
 * values at multiples of 30 and 45 degrees, vectors, strings, search, lookup, rands with
 * the same random sequence as OpenSCAD (mt19937 into a uniform real distribution), and the
 * type tests. */
#include "interp.h"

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

/* ---- argument helpers -------------------------------------------------------------------- */

static bool num_arg(const CallArgs *a, size_t i, double *out)
{
    if (i >= a->count || a->vals[i].type != VAL_NUM)
        return false;
    *out = a->vals[i].u.n;
    return true;
}

typedef double (*Fn1)(double);

static Value math1(const CallArgs *a, Fn1 f)
{
    double x;
    if (a->count == 1 && num_arg(a, 0, &x))
        return val_num(f(x));
    return val_undef();
}

static double f_abs(double x) { return fabs(x); }
static double f_sign(double x) { return x > 0 ? 1.0 : x < 0 ? -1.0 : 0.0; }
static double f_asin(double x) { return rad2deg(asin(x)); }
static double f_acos(double x) { return rad2deg(acos(x)); }
static double f_atan(double x) { return rad2deg(atan(x)); }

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

static Value f_rands(Lang *L, const CallArgs *a)
{
    double lo, hi, n, seed = 0;
    if (a->count < 3 || a->count > 4 || !num_arg(a, 0, &lo) || !num_arg(a, 1, &hi) ||
        !num_arg(a, 2, &n) || (a->count == 4 && !num_arg(a, 3, &seed))) {
        warn(L, a->call, "rands() expects min, max, count and an optional seed, all numbers");
        return val_undef();
    }
    if (!(n >= 0))
        n = 0;
    if (hi < lo) {  /* OpenSCAD orders the bounds */
        double t = lo;
        lo = hi;
        hi = t;
    }
    if (n > 1e8) {
        warn(L, a->call, "rands() count %.0f is too large", n);
        return val_undef();
    }
    Mt m;
    if (a->count == 4) {
        mt_seed(&m, (uint32_t)(long long)seed);
    } else {
        L->rand_state = L->rand_state * 6364136223846793005ull + 1442695040888963407ull;
        mt_seed(&m, (uint32_t)(L->rand_state >> 32) ^ (uint32_t)time(NULL));
    }
    size_t count = (size_t)n;
    Value r = val_vec(L, count);
    for (size_t i = 0; i < count; i++)
        vec_push(L, r.u.v, val_num((hi - lo) * mt_canonical(&m) + lo));
    return r;
}

/* ---- min and max ------------------------------------------------------------------------- */

static Value f_minmax(Lang *L, const CallArgs *a, bool is_max)
{
    const char *name = is_max ? "max" : "min";
    if (a->count == 0) {
        warn(L, a->call, "%s() number of parameters does not match", name);
        return val_undef();
    }
    double best = (double)NAN;
    bool any = false;
    if (a->count == 1 && a->vals[0].type == VAL_VEC) {
        const Vec *v = a->vals[0].u.v;
        for (size_t i = 0; i < v->count; i++) {
            if (v->items[i].type != VAL_NUM)
                continue;
            double x = v->items[i].u.n;
            if (!any || (is_max ? x > best : x < best))
                best = x;
            any = true;
        }
        if (!any) {
            warn(L, a->call, "%s() parameter could not be converted", name);
            return val_undef();
        }
        return val_num(best);
    }
    for (size_t i = 0; i < a->count; i++) {
        if (a->vals[i].type != VAL_NUM) {
            warn(L, a->call, "%s() parameter could not be converted", name);
            return val_undef();
        }
        double x = a->vals[i].u.n;
        if (!any || (is_max ? x > best : x < best))
            best = x;
        any = true;
    }
    return val_num(best);
}

/* ---- vectors ----------------------------------------------------------------------------- */

static Value f_norm(Lang *L, const CallArgs *a)
{
    if (a->count != 1 || a->vals[0].type != VAL_VEC) {
        warn(L, a->call, "Incorrect arguments to norm()");
        return val_undef();
    }
    const Vec *v = a->vals[0].u.v;
    double s = 0.0;
    for (size_t i = 0; i < v->count; i++) {
        if (v->items[i].type != VAL_NUM)
            return val_undef();
        s += v->items[i].u.n * v->items[i].u.n;
    }
    return val_num(sqrt(s));
}

static Value f_cross(Lang *L, const CallArgs *a)
{
    if (a->count != 2 || a->vals[0].type != VAL_VEC || a->vals[1].type != VAL_VEC) {
        warn(L, a->call, "Invalid type of parameters for cross()");
        return val_undef();
    }
    const Vec *x = a->vals[0].u.v, *y = a->vals[1].u.v;
    if (x->count != y->count || (x->count != 2 && x->count != 3)) {
        warn(L, a->call, "Invalid vector size of parameter for cross()");
        return val_undef();
    }
    double p[3] = {0, 0, 0}, q[3] = {0, 0, 0};
    for (size_t i = 0; i < x->count; i++) {
        if (x->items[i].type != VAL_NUM || y->items[i].type != VAL_NUM ||
            !isfinite(x->items[i].u.n) || !isfinite(y->items[i].u.n)) {
            warn(L, a->call, "Invalid value in parameter vector for cross()");
            return val_undef();
        }
        p[i] = x->items[i].u.n;
        q[i] = y->items[i].u.n;
    }
    if (x->count == 2)
        return val_num(p[0] * q[1] - p[1] * q[0]);
    Value r = val_vec(L, 3);
    vec_push(L, r.u.v, val_num(p[1] * q[2] - p[2] * q[1]));
    vec_push(L, r.u.v, val_num(p[2] * q[0] - p[0] * q[2]));
    vec_push(L, r.u.v, val_num(p[0] * q[1] - p[1] * q[0]));
    return r;
}

static Value f_len(Lang *L, const CallArgs *a)
{
    if (a->count == 1) {
        Value v = a->vals[0];
        if (v.type == VAL_VEC)
            return val_num((double)v.u.v->count);
        if (v.type == VAL_STR)
            return val_num((double)utf8_count(v.u.s->s, v.u.s->len));
    }
    warn(L, a->call, "len() parameter could not be converted");
    return val_undef();
}

static Value f_concat(Lang *L, const CallArgs *a)
{
    size_t n = 0;
    for (size_t i = 0; i < a->count; i++)
        n += a->vals[i].type == VAL_VEC ? a->vals[i].u.v->count : 1;
    Value r = val_vec(L, n);
    for (size_t i = 0; i < a->count; i++) {
        Value v = a->vals[i];
        if (v.type == VAL_VEC)
            for (size_t j = 0; j < v.u.v->count; j++)
                vec_push(L, r.u.v, val_retain(v.u.v->items[j]));
        else
            vec_push(L, r.u.v, val_retain(v));
    }
    return r;
}

/* lookup(key, [[k, v], ...]): linear interpolation, clamped at the ends. */
static Value f_lookup(Lang *L, const CallArgs *a)
{
    double key;
    if (a->count != 2 || !num_arg(a, 0, &key) || a->vals[1].type != VAL_VEC) {
        warn(L, a->call, "lookup() expects a number and a vector of [key, value] pairs");
        return val_undef();
    }
    const Vec *t = a->vals[1].u.v;
    double lo_k = 0, lo_v = 0, hi_k = 0, hi_v = 0;
    bool have_lo = false, have_hi = false;
    for (size_t i = 0; i < t->count; i++) {
        Value e = t->items[i];
        if (e.type != VAL_VEC || e.u.v->count < 2 || e.u.v->items[0].type != VAL_NUM ||
            e.u.v->items[1].type != VAL_NUM)
            continue;
        double k = e.u.v->items[0].u.n, v = e.u.v->items[1].u.n;
        if (k <= key && (!have_lo || k > lo_k)) {
            lo_k = k; lo_v = v; have_lo = true;
        }
        if (k >= key && (!have_hi || k < hi_k)) {
            hi_k = k; hi_v = v; have_hi = true;
        }
    }
    if (!have_lo && !have_hi)
        return val_undef();
    if (!have_lo)
        return val_num(hi_v);
    if (!have_hi)
        return val_num(lo_v);
    if (hi_k == lo_k)
        return val_num(lo_v);
    return val_num(lo_v + (key - lo_k) / (hi_k - lo_k) * (hi_v - lo_v));
}

/* ---- search ------------------------------------------------------------------------------ */

/* Does haystack entry e match needle n (comparing column col of a vector entry)? */
static bool search_hit(Value e, Value n, size_t col)
{
    if (e.type == VAL_VEC) {
        if (col >= e.u.v->count)
            return false;
        e = e.u.v->items[col];
    }
    return val_equal(e, n);
}

/* Indices of up to max (0: all) entries of hay matching needle. */
static Value search_one(Lang *L, Value needle, Value hay, size_t max, size_t col)
{
    Value r = val_vec(L, 0);
    if (hay.type == VAL_VEC) {
        for (size_t i = 0; i < hay.u.v->count; i++)
            if (search_hit(hay.u.v->items[i], needle, col)) {
                vec_push(L, r.u.v, val_num((double)i));
                if (max && r.u.v->count >= max)
                    break;
            }
    } else if (hay.type == VAL_STR && needle.type == VAL_STR) {
        size_t k = 0;
        for (size_t i = 0; i < hay.u.s->len; k++) {
            size_t j = i + 1;
            while (j < hay.u.s->len && ((unsigned char)hay.u.s->s[j] & 0xC0) == 0x80)
                j++;
            if (j - i == needle.u.s->len && !memcmp(hay.u.s->s + i, needle.u.s->s, j - i)) {
                vec_push(L, r.u.v, val_num((double)k));
                if (max && r.u.v->count >= max)
                    break;
            }
            i = j;
        }
    }
    return r;
}

static void search_add(Lang *L, Vec *out, Value hits, size_t max, bool flatten_single)
{
    if (max == 1 && flatten_single) {
        if (hits.u.v->count)
            vec_push(L, out, val_retain(hits.u.v->items[0]));
        val_release(L, hits);
        return;
    }
    vec_push(L, out, hits);
}

static Value f_search(Lang *L, const CallArgs *a)
{
    if (a->count < 2) {
        warn(L, a->call, "search() expects at least 2 arguments");
        return val_undef();
    }
    Value needle = a->vals[0], hay = a->vals[1];
    double nr = 1, col = 0;
    if (a->count > 2 && !num_arg(a, 2, &nr))
        nr = 1;
    if (a->count > 3 && !num_arg(a, 3, &col))
        col = 0;
    size_t max = nr >= 0 ? (size_t)nr : 1;
    size_t c = col >= 0 ? (size_t)col : 0;
    if (needle.type == VAL_NUM || needle.type == VAL_BOOL || needle.type == VAL_UNDEF) {
        return search_one(L, needle, hay, max, c);
    }
    Value r = val_vec(L, 0);
    if (needle.type == VAL_STR) {
        /* each character is searched for on its own */
        for (size_t i = 0; i < needle.u.s->len;) {
            size_t j = i + 1;
            while (j < needle.u.s->len && ((unsigned char)needle.u.s->s[j] & 0xC0) == 0x80)
                j++;
            Value ch = val_str(L, needle.u.s->s + i, j - i);
            Value hits = search_one(L, ch, hay, max, c);
            search_add(L, r.u.v, hits, max, true);
            val_release(L, ch);
            i = j;
        }
    } else if (needle.type == VAL_VEC) {
        for (size_t i = 0; i < needle.u.v->count; i++) {
            Value n = needle.u.v->items[i];
            Value hits = search_one(L, n, hay, max, c);
            if (max == 1) {
                if (hits.u.v->count) {
                    vec_push(L, r.u.v, val_retain(hits.u.v->items[0]));
                    val_release(L, hits);
                } else {
                    vec_push(L, r.u.v, hits);  /* an empty list marks a term not found */
                }
            } else {
                vec_push(L, r.u.v, hits);
            }
        }
    }
    return r;
}

/* ---- strings ----------------------------------------------------------------------------- */

static Value f_str(Lang *L, const CallArgs *a)
{
    Buf b;
    buf_init(&b, L);
    buf_add(&b, "", 0);
    for (size_t i = 0; i < a->count; i++)
        val_print(&b, a->vals[i], false);
    Value r = val_str(L, b.p, b.len);
    buf_fini(&b);
    return r;
}

static void chr_add(Buf *b, Value v)
{
    if (v.type == VAL_NUM) {
        double d = v.u.n;
        if (!(d >= 1 && d <= 0x10FFFF) || (d >= 0xD800 && d <= 0xDFFF))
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
    } else if (v.type == VAL_VEC) {
        for (size_t i = 0; i < v.u.v->count; i++)
            chr_add(b, v.u.v->items[i]);
    } else if (v.type == VAL_RANGE) {
        size_t n = range_count(v.u.r);
        for (size_t i = 0; n != SIZE_MAX && i < n && i < 1000000; i++)
            chr_add(b, val_num(v.u.r->begin + (double)i * v.u.r->step));
    }
}

static Value f_chr(Lang *L, const CallArgs *a)
{
    Buf b;
    buf_init(&b, L);
    buf_add(&b, "", 0);
    for (size_t i = 0; i < a->count; i++)
        chr_add(&b, a->vals[i]);
    Value r = val_str(L, b.p, b.len);
    buf_fini(&b);
    return r;
}

static Value f_ord(Lang *L, const CallArgs *a)
{
    if (a->count != 1) {
        warn(L, a->call, "ord() called with %zu arguments, only 1 argument expected", a->count);
        return val_undef();
    }
    Value v = a->vals[0];
    if (v.type != VAL_STR) {
        Buf b;
        buf_init(&b, L);
        val_print(&b, v, true);
        warn(L, a->call, "ord() argument %s is not of type string", b.p);
        buf_fini(&b);
        return val_undef();
    }
    if (v.u.s->len == 0)
        return val_undef();
    const unsigned char *s = (const unsigned char *)v.u.s->s;
    unsigned long cp = s[0];
    int extra = cp >= 0xF0 ? 3 : cp >= 0xE0 ? 2 : cp >= 0xC0 ? 1 : 0;
    if (extra)
        cp &= 0x3Fu >> extra;
    for (int i = 1; i <= extra && (size_t)i < v.u.s->len; i++)
        cp = (cp << 6) | (s[i] & 0x3F);
    return val_num((double)cp);
}

/* ---- modules on the stack ---------------------------------------------------------------- */

static Value f_parent_module(Lang *L, const CallArgs *a, Env *env)
{
    double n = 0;
    if (a->count > 0 && !num_arg(a, 0, &n)) {
        warn(L, a->call, "Parent module index is not a number");
        return val_undef();
    }
    size_t want = n >= 0 ? (size_t)n : 0, k = 0;
    for (Env *e = env; e; e = e->dyn)
        if (e->is_module && k++ == want)
            return val_str(L, e->module_name->name, e->module_name->len);
    char t[40];
    if (n < 0)
        warn(L, a->call, "Negative parent module index (%s) not allowed",
             lang_format_number(n, t));
    else
        warn(L, a->call, "Parent module index (%s) greater than the number of modules on the "
             "stack", lang_format_number(n, t));
    return val_undef();
}

static Value version(Lang *L)
{
    Value r = val_vec(L, 3);
    vec_push(L, r.u.v, val_num(2021));
    vec_push(L, r.u.v, val_num(1));
    vec_push(L, r.u.v, val_num(0));
    return r;
}

/* ---- dispatch ---------------------------------------------------------------------------- */

static bool is_type(const CallArgs *a, ValType t)
{
    return a->count >= 1 && a->vals[0].type == t;
}

bool builtin_call(Lang *L, const Atom *name, CallArgs *a, Env *env, Value *out)
{
    const char *n = name->name;
    double x, y;
    static const struct { const char *name; Fn1 f; } m1[] = {
        {"abs", f_abs}, {"sign", f_sign}, {"sin", deg_sin}, {"cos", deg_cos},
        {"tan", deg_tan}, {"asin", f_asin}, {"acos", f_acos}, {"atan", f_atan},
        {"floor", floor}, {"ceil", ceil}, {"round", round}, {"sqrt", sqrt}, {"exp", exp},
        {"ln", log},
    };
    for (size_t i = 0; i < sizeof m1 / sizeof m1[0]; i++)
        if (!strcmp(n, m1[i].name)) {
            *out = math1(a, m1[i].f);
            return true;
        }
    if (!strcmp(n, "atan2")) {
        *out = a->count == 2 && num_arg(a, 0, &y) && num_arg(a, 1, &x)
                   ? val_num(rad2deg(atan2(y, x))) : val_undef();
    } else if (!strcmp(n, "pow")) {
        *out = a->count == 2 && num_arg(a, 0, &x) && num_arg(a, 1, &y) ? val_num(pow(x, y))
                                                                         : val_undef();
    } else if (!strcmp(n, "log")) {
        if (a->count == 1 && num_arg(a, 0, &x))
            *out = val_num(log10(x));
        else if (a->count == 2 && num_arg(a, 0, &y) && num_arg(a, 1, &x))
            *out = val_num(log(x) / log(y));
        else
            *out = val_undef();
    } else if (!strcmp(n, "rands")) {
        *out = f_rands(L, a);
    } else if (!strcmp(n, "min") || !strcmp(n, "max")) {
        *out = f_minmax(L, a, n[1] == 'a');
    } else if (!strcmp(n, "norm")) {
        *out = f_norm(L, a);
    } else if (!strcmp(n, "cross")) {
        *out = f_cross(L, a);
    } else if (!strcmp(n, "len")) {
        *out = f_len(L, a);
    } else if (!strcmp(n, "concat")) {
        *out = f_concat(L, a);
    } else if (!strcmp(n, "lookup")) {
        *out = f_lookup(L, a);
    } else if (!strcmp(n, "search")) {
        *out = f_search(L, a);
    } else if (!strcmp(n, "str")) {
        *out = f_str(L, a);
    } else if (!strcmp(n, "chr")) {
        *out = f_chr(L, a);
    } else if (!strcmp(n, "ord")) {
        *out = f_ord(L, a);
    } else if (!strcmp(n, "version")) {
        *out = version(L);
    } else if (!strcmp(n, "version_num")) {
        *out = val_num(20210100);
    } else if (!strcmp(n, "parent_module")) {
        *out = f_parent_module(L, a, env);
    } else if (!strcmp(n, "is_undef")) {
        *out = val_bool(a->count >= 1 && a->vals[0].type == VAL_UNDEF);
    } else if (!strcmp(n, "is_bool")) {
        *out = val_bool(is_type(a, VAL_BOOL));
    } else if (!strcmp(n, "is_num")) {
        *out = val_bool(is_type(a, VAL_NUM));
    } else if (!strcmp(n, "is_string")) {
        *out = val_bool(is_type(a, VAL_STR));
    } else if (!strcmp(n, "is_list")) {
        *out = val_bool(is_type(a, VAL_VEC));
    } else if (!strcmp(n, "is_function")) {
        *out = val_bool(is_type(a, VAL_FUNC));
    } else {
        return false;
    }
    return true;
}
