/* value.c - the language's values: reference-counted heap objects, constructors, truth,
 * equality, and printing exactly as OpenSCAD 2021.01 prints (src/value.cc's rules). */
#include "interp.h"

#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <string.h>

/* ORDER ValType */
static const char *const type_names[] = {
    "undefined", "bool", "number", "string", "vector", "range", "function", "environment",
};

const char *val_type_name(ValType t) { return type_names[t]; }

/* ---- the heap ---------------------------------------------------------------------------- */

static size_t obj_size(const Obj *o)
{
    switch (o->type) {
    case VAL_STR: return sizeof(Str) + ((const Str *)o)->len + 1;
    case VAL_VEC: return sizeof(Vec);
    case VAL_RANGE: return sizeof(Range);
    case VAL_FUNC: return sizeof(Closure);
    default: return sizeof(Env);
    }
}

static void *obj_new(Lang *L, size_t size, ValType t)
{
    Obj *o = csg_mem_realloc(L->mem, NULL, 0, size);
    if (!o)
        lang_oom(L, (Span){0});
    memset(o, 0, size);
    o->rc = 1;
    o->type = t;
    o->next = L->objects.next;
    o->prev = &L->objects;
    L->objects.next->prev = o;
    L->objects.next = o;
    return o;
}

static void dead_push(Lang *L, Obj *o)
{
    if (L->ndead == L->capdead) {
        size_t ncap = L->capdead ? L->capdead * 2 : 64;
        Obj **n = csg_mem_realloc(L->mem, L->dead, L->capdead * sizeof *n, ncap * sizeof *n);
        if (!n)
            return;  /* leave it in the all-objects list: freed at the end of the run */
        L->dead = n;
        L->capdead = ncap;
    }
    L->dead[L->ndead++] = o;
}

static void drop(Lang *L, Value v)
{
    if (val_is_obj(v) && --v.u.o->rc == 0)
        dead_push(L, v.u.o);
}

static void drop_obj(Lang *L, Obj *o)
{
    if (o && --o->rc == 0)
        dead_push(L, o);
}

/* Frees one object whose count is zero, queueing what it held. */
static void free_one(Lang *L, Obj *o)
{
    switch (o->type) {
    case VAL_VEC: {
        Vec *v = (Vec *)o;
        for (size_t i = 0; i < v->count; i++)
            drop(L, v->items[i]);
        csg_mem_free(L->mem, v->items, v->cap * sizeof *v->items);
        break;
    }
    case VAL_FUNC:
        drop_obj(L, &((Closure *)o)->env->o);
        break;
    case OBJ_ENV: {
        Env *e = (Env *)o;
        for (size_t i = 0; i < e->count; i++)
            drop(L, e->vars[i].v);
        csg_mem_free(L->mem, e->vars, env_vars_bytes(e->cap));
        drop_obj(L, e->parent ? &e->parent->o : NULL);
        drop_obj(L, e->dyn ? &e->dyn->o : NULL);
        drop_obj(L, e->children_env ? &e->children_env->o : NULL);
        break;
    }
    default:
        break;
    }
    o->prev->next = o->next;
    o->next->prev = o->prev;
    csg_mem_free(L->mem, o, obj_size(o));
}

void obj_release(Lang *L, Obj *o)
{
    if (--o->rc)
        return;
    dead_push(L, o);
    if (L->freeing)
        return;  /* an outer call is draining the queue */
    L->freeing = true;
    while (L->ndead)
        free_one(L, L->dead[--L->ndead]);
    L->freeing = false;
}

void val_release(Lang *L, Value v)
{
    if (val_is_obj(v))
        obj_release(L, v.u.o);
}

Value val_str(Lang *L, const char *s, size_t len)
{
    Str *o = obj_new(L, sizeof(Str) + len + 1, VAL_STR);
    o->len = len;
    memcpy(o->s, s, len);
    o->s[len] = '\0';
    Value v = {0};
    v.type = VAL_STR;
    v.u.s = o;
    return v;
}

Value val_vec(Lang *L, size_t cap)
{
    Vec *o = obj_new(L, sizeof(Vec), VAL_VEC);
    if (cap) {
        o->items = csg_mem_realloc(L->mem, NULL, 0, cap * sizeof *o->items);
        if (!o->items) {
            o->o.rc = 0;
            free_one(L, &o->o);
            lang_oom(L, (Span){0});
        }
        o->cap = cap;
    }
    Value v = {0};
    v.type = VAL_VEC;
    v.u.v = o;
    return v;
}

void vec_push(Lang *L, Vec *v, Value item)
{
    if (v->count == v->cap) {
        size_t ncap = v->cap ? v->cap * 2 : 4;
        Value *n = csg_mem_realloc(L->mem, v->items, v->cap * sizeof *n, ncap * sizeof *n);
        if (!n) {
            val_release(L, item);
            lang_oom(L, (Span){0});
        }
        v->items = n;
        v->cap = ncap;
    }
    if (item.type == VAL_VEC && item.u.v->depth >= v->depth) {
        if (item.u.v->depth >= VEC_DEPTH_MAX) {
            val_release(L, item);
            lang_raise_here(L, "vectors nested more than %d deep", VEC_DEPTH_MAX);
        }
        v->depth = item.u.v->depth + 1;
    }
    v->items[v->count++] = item;
}

Value val_range(Lang *L, double b, double s, double e)
{
    Range *o = obj_new(L, sizeof(Range), VAL_RANGE);
    o->begin = b;
    o->step = s;
    o->end = e;
    Value v = {0};
    v.type = VAL_RANGE;
    v.u.r = o;
    return v;
}

Value val_closure(Lang *L, const Expr *lit, Env *env)
{
    Closure *o = obj_new(L, sizeof(Closure), VAL_FUNC);
    o->lit = lit;
    o->env = env_retain(env);
    Value v = {0};
    v.type = VAL_FUNC;
    v.u.f = o;
    return v;
}

/* ---- truth and equality ------------------------------------------------------------------ */

bool val_truthy(Value v)
{
    switch (v.type) {
    case VAL_UNDEF: return false;
    case VAL_BOOL: return v.u.b;
    case VAL_NUM: return v.u.n != 0.0;
    case VAL_STR: return v.u.s->len > 0;
    case VAL_VEC: return v.u.v->count > 0;
    default: return true;
    }
}

int val_order_scalar(Value x, Value y)
{
    switch (x.type) {
    case VAL_NUM: return x.u.n < y.u.n ? -1 : y.u.n < x.u.n;
    case VAL_BOOL: return x.u.b < y.u.b ? -1 : y.u.b < x.u.b;
    default: {
        int c = strcmp(x.u.s->s, y.u.s->s);
        return c < 0 ? -1 : c > 0;
    }
    }
}

bool val_equal(Value a, Value b)
{
    if (a.type != b.type)
        return false;
    switch (a.type) {
    case VAL_UNDEF: return true;
    case VAL_BOOL: return a.u.b == b.u.b;
    case VAL_NUM: return a.u.n == b.u.n;  /* the language's ==: exact, as OpenSCAD */
    case VAL_STR:
        return a.u.s->len == b.u.s->len && !memcmp(a.u.s->s, b.u.s->s, a.u.s->len);
    case VAL_VEC:
        if (a.u.v->count != b.u.v->count)
            return false;
        for (size_t i = 0; i < a.u.v->count; i++)
            if (!val_equal(a.u.v->items[i], b.u.v->items[i]))
                return false;
        return true;
    case VAL_RANGE:
        return a.u.r->begin == b.u.r->begin && a.u.r->step == b.u.r->step &&
               a.u.r->end == b.u.r->end;
    default:
        return a.u.o == b.u.o;
    }
}

size_t utf8_count(const char *s, size_t len)
{
    size_t n = 0;
    for (size_t i = 0; i < len; i++)
        n += ((unsigned char)s[i] & 0xC0) != 0x80;
    return n;
}

/* ---- printing ---------------------------------------------------------------------------- */

/* Memory an error cannot leak: the cells of a vector object that holds no values (its count
 * stays 0), the holder itself in the cell before the block.  tracked_free releases it; if an
 * error unwinds past its owner, it goes with every other object at the end of the run. */
void *tracked_alloc(Lang *L, size_t bytes)
{
    Value h = val_vec(L, 1 + (bytes + sizeof(Value) - 1) / sizeof(Value));
    h.u.v->items[0] = h;
    return h.u.v->items + 1;
}

void tracked_free(Lang *L, void *p)
{
    if (p)
        val_release(L, ((Value *)p)[-1]);
}

void buf_init(Buf *b, Lang *L)
{
    b->p = NULL;
    b->len = b->cap = 0;
    b->L = L;
}

void buf_add(Buf *b, const char *s, size_t n)
{
    if (b->len + n + 1 > b->cap) {
        size_t ncap = b->cap ? b->cap : 64;
        while (ncap < b->len + n + 1)
            ncap *= 2;
        char *p = tracked_alloc(b->L, ncap);
        if (b->len)
            memcpy(p, b->p, b->len);
        tracked_free(b->L, b->p);
        b->p = p;
        b->cap = ncap;
    }
    memcpy(b->p + b->len, s, n);
    b->len += n;
    b->p[b->len] = '\0';
}

void buf_puts(Buf *b, const char *s) { buf_add(b, s, strlen(s)); }

void buf_fini(Buf *b)
{
    tracked_free(b->L, b->p);
    b->p = NULL;
    b->len = b->cap = 0;
}

/* x as "%.5e" would print it, but with an exact tie rounded away from zero, as OpenSCAD
 * does (100000.5 prints 100001, where printf's ties-to-even gives 100000).  printf rounds
 * every other case correctly; a tie is only possible when the 17-digit form shows a 5 and
 * zeros after the sixth digit, and only then is the exact expansion printed to decide. */
static void six_digits(double x, char *out, size_t n)
{
    char wide[40];
    snprintf(wide, sizeof wide, "%.16e", fabs(x));  /* d.dddddd5000000000e+X */
    if (strncmp(wide + 7, "5000000000", 10) == 0) {
        char exact[1100];  /* a double's exact expansion has at most 767 digits */
        snprintf(exact, sizeof exact, "%.1000e", fabs(x));
        const char *tail = exact + 8;  /* the digits after the 5 */
        if (tail[strspn(tail, "0")] == 'e') {
            /* an exact tie: nudge the magnitude up so printf rounds away from zero */
            snprintf(out, n, "%.5e", copysign(nextafter(fabs(x), (double)INFINITY), x));
            return;
        }
    }
    snprintf(out, n, "%.5e", x);
}

/* OpenSCAD's number text: rounded to 6 significant digits, trailing zeros dropped; the
 * exponent form d.ddddde±X when the rounded value is >= 1e6 or < 1e-5. */
char *lang_format_number(double x, char *buf)
{
    if (isnan(x))
        return strcpy(buf, "nan");
    if (isinf(x))
        return strcpy(buf, x < 0 ? "-inf" : "inf");
    if (x == 0.0)
        return strcpy(buf, "0");
    char tmp[40];
    six_digits(x, tmp, sizeof tmp);
    const char *p = tmp;
    bool neg = *p == '-';
    if (neg)
        p++;
    char digits[8];
    int nd = 0;
    for (; *p && *p != 'e'; p++)
        if (*p >= '0' && *p <= '9')
            digits[nd++] = *p;
    int exp = atoi(p + 1);
    while (nd > 1 && digits[nd - 1] == '0')
        nd--;
    char *o = buf;
    if (neg)
        *o++ = '-';
    if (exp < -5 || exp >= 6) {
        *o++ = digits[0];
        if (nd > 1) {
            *o++ = '.';
            for (int i = 1; i < nd; i++)
                *o++ = digits[i];
        }
        o += sprintf(o, "e%c%d", exp < 0 ? '-' : '+', exp < 0 ? -exp : exp);
    } else if (exp >= 0) {
        for (int i = 0; i <= exp; i++)
            *o++ = i < nd ? digits[i] : '0';
        if (nd > exp + 1) {
            *o++ = '.';
            for (int i = exp + 1; i < nd; i++)
                *o++ = digits[i];
        }
        *o = '\0';
    } else {
        *o++ = '0';
        *o++ = '.';
        for (int i = 0; i < -exp - 1; i++)
            *o++ = '0';
        for (int i = 0; i < nd; i++)
            *o++ = digits[i];
        *o = '\0';
    }
    return buf;
}

static void print_num(Buf *b, double x)
{
    char t[40];
    buf_puts(b, lang_format_number(x, t));
}

void val_print(Buf *b, Value v, bool quote)
{
    switch (v.type) {
    case VAL_UNDEF: buf_puts(b, "undef"); break;
    case VAL_BOOL: buf_puts(b, v.u.b ? "true" : "false"); break;
    case VAL_NUM: print_num(b, v.u.n); break;
    case VAL_STR:
        if (quote)
            buf_add(b, "\"", 1);
        buf_add(b, v.u.s->s, v.u.s->len);
        if (quote)
            buf_add(b, "\"", 1);
        break;
    case VAL_VEC:
        buf_add(b, "[", 1);
        for (size_t i = 0; i < v.u.v->count; i++) {
            if (i)
                buf_add(b, ", ", 2);
            val_print(b, v.u.v->items[i], true);
        }
        buf_add(b, "]", 1);
        break;
    case VAL_RANGE:
        buf_add(b, "[", 1);
        print_num(b, v.u.r->begin);
        buf_add(b, " : ", 3);
        print_num(b, v.u.r->step);
        buf_add(b, " : ", 3);
        print_num(b, v.u.r->end);
        buf_add(b, "]", 1);
        break;
    case VAL_FUNC:
        expr_print(b, v.u.f->lit);
        break;
    default:
        buf_puts(b, "?");
        break;
    }
}
