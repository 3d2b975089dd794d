/* eval.c - expressions -> values: operators with OpenSCAD 2021.01's rules, list
 * comprehensions, and calls of functions with tail calls run in a loop, so a tail-recursive
 * function never grows the C stack.  Runtime errors unwind through lang_raise. */
#include "interp.h"

#include <math.h>
#include <string.h>

enum {
    LC_MAX_ELEMENTS = 1000000,  /* OpenSCAD: a comprehension range yields at most 999,999 */
    CFOR_MAX_ITERATIONS = 1000000,  /* OpenSCAD's limit: the 1,000,001st iteration is an error */
    TAIL_MAX_ITERATIONS = 1000000,   /* OpenSCAD: self tail calls loop at most this often */
};

/* ---- arithmetic -------------------------------------------------------------------------- */

static const char *op_text(TokKind k)
{
    switch (k) {
    case TOK_PLUS: return "+";
    case TOK_MINUS: return "-";
    case TOK_STAR: return "*";
    case TOK_SLASH: return "/";
    case TOK_PERCENT: return "%";
    case TOK_CARET: return "^";
    case TOK_LT: return "<";
    case TOK_LE: return "<=";
    case TOK_GT: return ">";
    case TOK_GE: return ">=";
    case TOK_EQ: return "==";
    case TOK_NE: return "!=";
    case TOK_AND: return "&&";
    case TOK_OR: return "||";
    case TOK_BANG: return "!";
    default: return "?";
    }
}

static Value arith(Lang *L, TokKind op, Value a, Value b, Span sp, bool quiet);

static Value undefined_op(Lang *L, TokKind op, Value a, Value b, Span sp, bool quiet)
{
    if (!quiet)
        warn(L, sp, "undefined operation (%s %s %s)", val_type_name(a.type), op_text(op),
             val_type_name(b.type));
    return val_undef();
}

/* Element-wise a op b over the shorter vector (either side may be a scalar). */
static Value elementwise(Lang *L, TokKind op, Value a, Value b, Span sp)
{
    size_t n = a.type == VAL_VEC && b.type == VAL_VEC
                   ? (a.u.v->count < b.u.v->count ? a.u.v->count : b.u.v->count)
                   : a.type == VAL_VEC ? a.u.v->count : b.u.v->count;
    Value r = val_vec(L, n);
    for (size_t i = 0; i < n; i++) {
        Value x = a.type == VAL_VEC ? a.u.v->items[i] : a;
        Value y = b.type == VAL_VEC ? b.u.v->items[i] : b;
        vec_push(L, r.u.v, arith(L, op, x, y, sp, true));
    }
    return r;
}

/* ---- vector and matrix products ---------------------------------------------------------
 * vector * vector is dispatched on the types of the two first elements, as OpenSCAD does:
 * numbers and numbers make a dot product, number and vector vector*matrix, vector and
 * number matrix*vector, vectors and vectors matrix*matrix.  Each check fails with
 * OpenSCAD's own message and in OpenSCAD's order; vector*matrix reports the failures of its
 * inner product twice (once bare, once with the place), as 2021.01 does. */

typedef struct MatErr { char text[200]; } MatErr;

static size_t vec_len(Value v) { return v.type == VAL_VEC ? v.u.v->count : 0; }

static Value row_of(const Vec *m, size_t r) { return m->items[r]; }

/* The dot product of two equally long vectors whose elements must all be numbers, or false
 * with OpenSCAD's message about the first non-number of v. */
static bool dot_checked(const Vec *row, const Vec *v, double *out, MatErr *err)
{
    double s = 0.0;
    for (size_t i = 0; i < v->count; i++) {
        if (v->items[i].type != VAL_NUM) {
            snprintf(err->text, sizeof err->text,
                     "Vector must contain only numbers. Problem at index %zu", i);
            return false;
        }
        s += row->items[i].u.n * v->items[i].u.n;
    }
    *out = s;
    return true;
}

/* Is row r of m a vector of cols numbers?  On failure err holds OpenSCAD's message. */
static bool matrix_row_ok(const Vec *m, size_t r, size_t cols, bool numbers, MatErr *err)
{
    Value row = row_of(m, r);
    if (row.type != VAL_VEC || row.u.v->count != cols) {
        snprintf(err->text, sizeof err->text, "Matrix must be rectangular. Problem at row %zu",
                 r);
        return false;
    }
    for (size_t c = 0; numbers && c < cols; c++)
        if (row.u.v->items[c].type != VAL_NUM) {
            snprintf(err->text, sizeof err->text,
                     "Matrix must contain only numbers. Problem at row %zu, col %zu", r, c);
            return false;
        }
    return true;
}

/* x * y for two vectors of numbers (the first elements are numbers). */
static Value dot_product(Lang *L, const Vec *x, const Vec *y, Span sp)
{
    if (x->count != y->count) {
        warn(L, sp, "vector*vector requires matching lengths (%zu != %zu)", x->count,
             y->count);
        return val_undef();
    }
    double s = 0.0;
    for (size_t i = 0; i < x->count; i++) {
        Value a = x->items[i], b = y->items[i];
        if (a.type != VAL_NUM || b.type != VAL_NUM)
            return undefined_op(L, TOK_STAR, a, b, sp, false);
        s += a.u.n * b.u.n;
    }
    return val_num(s);
}

/* matrix * vector: each row is checked, then multiplied, in turn. */
static Value matrix_vector(Lang *L, const Vec *m, const Vec *v, Span sp)
{
    size_t cols = vec_len(m->items[0]);
    if (cols != v->count) {
        warn(L, sp, "matrix*vector requires matrix column count to match vector length "
             "(%zu != %zu)", cols, v->count);
        return val_undef();
    }
    Value r = val_vec(L, m->count);
    for (size_t i = 0; i < m->count; i++) {
        MatErr err;
        double d;
        if (!matrix_row_ok(m, i, cols, true, &err) ||
            !dot_checked(m->items[i].u.v, v, &d, &err)) {
            warn(L, sp, "%s", err.text);
            val_release(L, r);
            return val_undef();
        }
        vec_push(L, r.u.v, val_num(d));
    }
    return r;
}

/* v * m without the length check and without printing: column by column, after checking
 * that m is rectangular.  Returns undef with err set on failure. */
static Value vector_matrix_core(Lang *L, const Vec *v, const Vec *m, MatErr *err)
{
    size_t cols = vec_len(m->items[0]);
    for (size_t i = 0; i < m->count; i++)
        if (!matrix_row_ok(m, i, cols, false, err))
            return val_undef();
    Value r = val_vec(L, cols);
    for (size_t j = 0; j < cols; j++) {
        double s = 0.0;
        for (size_t i = 0; i < v->count; i++) {
            Value x = v->items[i], y = m->items[i].u.v->items[j];
            if (x.type != VAL_NUM)
                snprintf(err->text, sizeof err->text,
                         "Vector must contain only numbers. Problem at index %zu", i);
            else if (y.type != VAL_NUM)
                snprintf(err->text, sizeof err->text,
                         "Matrix must contain only numbers. Problem at row %zu, col %zu", i, j);
            if (x.type != VAL_NUM || y.type != VAL_NUM) {
                val_release(L, r);
                return val_undef();
            }
            s += x.u.n * y.u.n;
        }
        vec_push(L, r.u.v, val_num(s));
    }
    return r;
}

static Value vector_matrix(Lang *L, const Vec *v, const Vec *m, Span sp)
{
    if (v->count != m->count) {
        warn(L, sp, "vector*matrix requires vector length to match matrix row count "
             "(%zu != %zu)", v->count, m->count);
        return val_undef();
    }
    MatErr err;
    Value r = vector_matrix_core(L, v, m, &err);
    if (r.type == VAL_UNDEF) {
        warn(L, (Span){0}, "%s", err.text);
        warn(L, sp, "%s", err.text);
    }
    return r;
}

/* a * b, row by row of a. */
static Value matrix_matrix(Lang *L, const Vec *a, const Vec *b, Span sp)
{
    size_t cols = vec_len(a->items[0]);
    if (cols != b->count) {
        warn(L, sp, "matrix*matrix requires left operand column count to match right operand "
             "row count (%zu != %zu)", cols, b->count);
        return val_undef();
    }
    Value r = val_vec(L, a->count);
    for (size_t i = 0; i < a->count; i++) {
        Value row = a->items[i];
        Value p = val_undef();
        MatErr err;
        if (vec_len(row) != b->count)
            warn(L, sp, "matrix*matrix left operand row length does not match right operand "
                 "row count (%zu != %zu) at row %zu", vec_len(row), b->count, i);
        else if ((p = vector_matrix_core(L, row.u.v, b, &err)).type == VAL_UNDEF) {
            warn(L, (Span){0}, "%s", err.text);
            warn(L, sp, "%s\n\twhile processing left operand at row %zu", err.text, i);
        }
        if (p.type == VAL_UNDEF) {
            val_release(L, r);
            return val_undef();
        }
        vec_push(L, r.u.v, p);
    }
    return r;
}

static Value multiply_vectors(Lang *L, Value a, Value b, Span sp)
{
    const Vec *x = a.u.v, *y = b.u.v;
    if (!x->count || !y->count) {
        warn(L, sp, "Multiplication is undefined on empty vectors");
        return val_undef();
    }
    ValType tx = x->items[0].type, ty = y->items[0].type;
    if (tx == VAL_NUM && ty == VAL_NUM)
        return dot_product(L, x, y, sp);
    if (tx == VAL_NUM && ty == VAL_VEC)
        return vector_matrix(L, x, y, sp);
    if (tx == VAL_VEC && ty == VAL_NUM)
        return matrix_vector(L, x, y, sp);
    if (tx == VAL_VEC && ty == VAL_VEC)
        return matrix_matrix(L, x, y, sp);
    warn(L, sp, "undefined vector*vector multiplication where first elements are types %s "
         "and %s", val_type_name(tx), val_type_name(ty));
    return val_undef();
}

/* ---- ordering ---------------------------------------------------------------------------
 * Numbers compare as IEEE doubles.  Strings, bools and ranges (begin, step, end) are
 * ordered; vectors lexicographically, with < tried both ways on each element pair, so equal
 * and unordered (nan) pairs are passed over.  For vectors OpenSCAD derives > <= >= from <:
 * a > b is b < a, a <= b is !(b < a).  Anything else is an undefined operation. */

typedef enum { ORD_FALSE, ORD_TRUE, ORD_UNDEF } Ord;

static Ord ord_of(bool b) { return b ? ORD_TRUE : ORD_FALSE; }

/* Appends to msg why x OP y is undefined, as OpenSCAD words it. */
static void undefined_text(Buf *msg, Value x, const char *op, Value y)
{
    char t[120];
    if (x.type == y.type)  /* undef or function against its own kind */
        snprintf(t, sizeof t, "operation undefined (%s %s %s)", val_type_name(x.type), op,
                 val_type_name(y.type));
    else
        snprintf(t, sizeof t, "undefined operation (%s %s %s)", val_type_name(x.type), op,
                 val_type_name(y.type));
    buf_puts(msg, t);
}

/* Orders x against y, each comparison made once: -1 for x < y, 1 for y < x, 0 for
 * neither (equal, or unordered like nan), 2 for an undefined operation with the reason in
 * msg.  A vector's pairs are tried in turn until one is ordered, so asking "x < y" and then
 * "y < x" of every pair, as OpenSCAD's definition reads, gives the same answers without
 * the time doubling at every level of nesting. */
static int order(Value x, Value y, Buf *msg)
{
    if (x.type != y.type) {
        undefined_text(msg, x, "<", y);
        return 2;
    }
    switch (x.type) {
    case VAL_NUM: case VAL_BOOL: case VAL_STR: return val_order_scalar(x, y);
    case VAL_VEC: {
        const Vec *a = x.u.v, *b = y.u.v;
        size_t n = a->count < b->count ? a->count : b->count;
        for (size_t i = 0; i < n; i++) {
            int o = order(a->items[i], b->items[i], msg);
            if (o == 2) {
                char t[64];
                snprintf(t, sizeof t, "\n\tin vector comparison at index %zu", i);
                buf_puts(msg, t);
            }
            if (o)
                return o;
        }
        return a->count < b->count ? -1 : b->count < a->count;
    }
    case VAL_RANGE: {
        const Range *p = x.u.r, *q = y.u.r;
        double u[3] = {p->begin, p->step, p->end}, w[3] = {q->begin, q->step, q->end};
        for (int i = 0; i < 3; i++)
            if (u[i] < w[i] || w[i] < u[i])
                return u[i] < w[i] ? -1 : 1;
        return 0;
    }
    default:
        undefined_text(msg, x, "<", y);
        return 2;
    }
}

/* x < y; ORD_UNDEF with the reason in msg when the types cannot be ordered. */
static Ord less(Value x, Value y, Buf *msg)
{
    int o = order(x, y, msg);
    return o == 2 ? ORD_UNDEF : ord_of(o < 0);
}

/* a OP b for < <= > >=. */
static Value ordering(Lang *L, TokKind op, Value a, Value b, Span sp, bool quiet)
{
    if (a.type == VAL_NUM && b.type == VAL_NUM) {
        double x = a.u.n, y = b.u.n;
        return val_bool(op == TOK_LT ? x < y : op == TOK_LE ? x <= y : op == TOK_GT ? x > y
                                                                     : x >= y);
    }
    Buf msg;
    buf_init(&msg, L);
    Ord o;
    if (a.type != b.type || a.type == VAL_UNDEF || a.type == VAL_FUNC) {
        undefined_text(&msg, a, op_text(op), b);
        o = ORD_UNDEF;
    } else if (op == TOK_LT || op == TOK_GE) {
        o = less(a, b, &msg);
    } else {
        o = less(b, a, &msg);
    }
    if (o != ORD_UNDEF && (op == TOK_LE || op == TOK_GE))
        o = o == ORD_TRUE ? ORD_FALSE : ORD_TRUE;
    if (o == ORD_UNDEF && !quiet)
        warn(L, sp, "%s", msg.p);
    buf_fini(&msg);
    return o == ORD_UNDEF ? val_undef() : val_bool(o == ORD_TRUE);
}

/* a op b for the arithmetic and ordering operators.  quiet: inside a vector operation,
 * where OpenSCAD gives undef elements without a warning. */
static Value arith(Lang *L, TokKind op, Value a, Value b, Span sp, bool quiet)
{
    if (a.type == VAL_NUM && b.type == VAL_NUM) {
        double x = a.u.n, y = b.u.n;
        switch (op) {
        case TOK_PLUS: return val_num(x + y);
        case TOK_MINUS: return val_num(x - y);
        case TOK_STAR: return val_num(x * y);
        case TOK_SLASH: return val_num(x / y);
        case TOK_PERCENT: return val_num(fmod(x, y));
        case TOK_CARET: return val_num(pow(x, y));
        default: break;
        }
    }
    switch (op) {
    case TOK_EQ: return val_bool(val_equal(a, b));
    case TOK_NE: return val_bool(!val_equal(a, b));
    case TOK_LT: case TOK_LE: case TOK_GT: case TOK_GE:
        return ordering(L, op, a, b, sp, quiet);
    case TOK_PLUS: case TOK_MINUS:
        if (a.type == VAL_VEC && b.type == VAL_VEC)
            return elementwise(L, op, a, b, sp);
        break;
    case TOK_STAR:
        if (a.type == VAL_VEC && b.type == VAL_VEC)
            return multiply_vectors(L, a, b, sp);
        if ((a.type == VAL_VEC && b.type == VAL_NUM) || (a.type == VAL_NUM && b.type == VAL_VEC))
            return elementwise(L, op, a, b, sp);
        break;
    case TOK_SLASH:
        if ((a.type == VAL_VEC && b.type == VAL_NUM) || (a.type == VAL_NUM && b.type == VAL_VEC))
            return elementwise(L, op, a, b, sp);
        break;
    default:
        break;
    }
    return undefined_op(L, op, a, b, sp, quiet);
}

static Value negate(Lang *L, Value a, Span sp, bool quiet)
{
    if (a.type == VAL_NUM)
        return val_num(-a.u.n);
    if (a.type == VAL_VEC) {
        Value r = val_vec(L, a.u.v->count);
        for (size_t i = 0; i < a.u.v->count; i++)
            vec_push(L, r.u.v, negate(L, a.u.v->items[i], sp, true));
        return r;
    }
    if (!quiet)
        warn(L, sp, "undefined operation (-%s)", val_type_name(a.type));
    return val_undef();
}

/* ---- indexing ---------------------------------------------------------------------------- */

/* Byte offset of the code point number idx in s, or -1. */
static long utf8_offset(const Str *s, size_t idx, size_t *clen)
{
    size_t k = 0;
    for (size_t i = 0; i < s->len; i++) {
        if (((unsigned char)s->s[i] & 0xC0) == 0x80)
            continue;
        if (k++ == idx) {
            size_t j = i + 1;
            while (j < s->len && ((unsigned char)s->s[j] & 0xC0) == 0x80)
                j++;
            *clen = j - i;
            return (long)i;
        }
    }
    return -1;
}

/* Number of elements of a range as OpenSCAD 2021.01 counts them: none when a part is nan
 * or the step points away from the end, one when begin == end or the step is infinite, and
 * SIZE_MAX (OpenSCAD's 4294967295, "too many") for a zero step or an infinite end.  The
 * step count is nudged up by one ulp, so [0:0.1:0.3] has its four elements, and is then
 * wrapped to 32 bits the way a plain C conversion on x86-64 does it, so that even the
 * counts OpenSCAD gets for absurd ranges ([0:1:1e10]) come out the same. */
size_t range_count(const Range *r)
{
    double b = r->begin, s = r->step, e = r->end;
    if (isnan(b) || isnan(s) || isnan(e))
        return 0;
    if (s == 0.0)
        return b == e ? 0 : SIZE_MAX;
    if ((s > 0 && b > e) || (s < 0 && b < e))
        return 0;
    if (b == e || isinf(s))
        return 1;
    if (isinf(b) || isinf(e))
        return SIZE_MAX;
    double q = nextafter((e - b) / s, 4294967295.0);
    int64_t whole = fabs(q) < 9.2e18 ? (int64_t)q : INT64_MIN;  /* cvttsd2si */
    uint32_t steps = (uint32_t)(uint64_t)whole;
    return steps == UINT32_MAX ? SIZE_MAX : (size_t)steps + 1;
}

/* Element i of a range: begin + i * step, and begin itself first, so an infinite step
 * still yields its begin. */
static double range_at(const Range *r, size_t i)
{
    return i ? r->begin + (double)i * r->step : r->begin;
}

/* obj[idx].  The index is truncated toward zero (so -0.5 is 0); a bad index or a
 * non-indexable value gives undef without a warning.  A range indexes as the vector
 * [begin, step, end], as OpenSCAD's does. */
static Value index_value(Lang *L, Value obj, Value idx)
{
    if (idx.type != VAL_NUM || !(idx.u.n > -1.0) || isinf(idx.u.n))
        return val_undef();
    double fi = trunc(idx.u.n);
    if (obj.type == VAL_VEC) {
        if (fi >= (double)obj.u.v->count)
            return val_undef();
        return val_retain(obj.u.v->items[(size_t)fi]);
    }
    if (obj.type == VAL_STR) {
        size_t cl;
        if (fi >= (double)obj.u.s->len)
            return val_undef();
        long off = utf8_offset(obj.u.s, (size_t)fi, &cl);
        return off < 0 ? val_undef() : val_str(L, obj.u.s->s + off, cl);
    }
    if (obj.type == VAL_RANGE && fi < 3.0) {
        const Range *r = obj.u.r;
        return val_num(fi == 0.0 ? r->begin : fi == 1.0 ? r->step : r->end);
    }
    return val_undef();
}

static Value member(Lang *L, Value obj, const Atom *name)
{
    const Atoms *a = L->a;
    if (!name)
        return val_undef();
    if (obj.type == VAL_VEC) {
        size_t i = name == a->x ? 0 : name == a->y ? 1 : name == a->z ? 2 : SIZE_MAX;
        if (i < obj.u.v->count)
            return val_retain(obj.u.v->items[i]);
    } else if (obj.type == VAL_RANGE) {
        if (name == a->begin) return val_num(obj.u.r->begin);
        if (name == a->step) return val_num(obj.u.r->step);
        if (name == a->end) return val_num(obj.u.r->end);
    }
    return val_undef();
}

/* ---- ranges and comprehensions ----------------------------------------------------------- */


/* Is e a number literal, signs included?  OpenSCAD checks the direction of a range only
 * when all its parts are written as numbers: [1:1:0] warns, [1:1:n] does not. */
static bool literal(const Expr *e)
{
    while (e->kind == EX_UNARY && e->u.op.op != TOK_BANG)
        e = e->u.op.a;
    return e->kind == EX_NUM;
}

/* The number a range part evaluates to, or false: OpenSCAD stops at the first part that
 * is not a number, evaluating begin, then end, then step. */
static bool range_part(Lang *L, const Expr *e, Env *env, double *out)
{
    Value v = eval_expr(L, e, env);
    bool ok = v.type == VAL_NUM;
    *out = ok ? v.u.n : 0.0;
    val_release(L, v);
    return ok;
}

static Value eval_range(Lang *L, const Expr *e, Env *env)
{
    double bb, ee, st = 1.0;
    if (!range_part(L, e->u.range.begin, env, &bb) || !range_part(L, e->u.range.end, env, &ee) ||
        (e->u.range.step && !range_part(L, e->u.range.step, env, &st)))
        return val_undef();
    bool check = e->u.range.step && literal(e->u.range.begin) && literal(e->u.range.step) &&
                 literal(e->u.range.end) && isfinite(bb) && isfinite(st) && isfinite(ee);
    if (check && ((st > 0 && bb > ee) || (st < 0 && bb < ee)))
        warn(L, e->span, st > 0 ? "begin is greater than the end, but step is positive"
                                : "begin is smaller than the end, but step is negative");
    if (!e->u.range.step && bb > ee) {
        diag_at(L, LANG_DEPRECATED, e->span,
                "Using ranges of the form [begin:end] with begin value greater than the "
                "end value is deprecated");
        double t = bb;
        bb = ee;
        ee = t;
    }
    return val_range(L, bb, st, ee);
}

/* Checks a range before iterating it; returns its element count, or 0 (with OpenSCAD's
 * warning when it has limit elements or more).  A wrong-way step was reported when the
 * range was made. */
size_t range_iterations(Lang *L, const Range *r, size_t limit, Span sp)
{
    size_t n = range_count(r);
    if (n == SIZE_MAX || n >= limit) {
        warn(L, sp, "Bad range parameter in for statement: too many elements (%.0f)",
             n == SIZE_MAX ? 4294967295.0 : (double)n);
        return 0;
    }
    return n;
}

static void lc_expand(Lang *L, const Expr *e, Env *env, Vec *out);

/* Calls body(item) for each element of an iterable value v, as for() iterates. */
typedef void (*IterFn)(Lang *L, Value item, void *ctx);
void iterate_value(Lang *L, Value v, size_t limit, Span sp, IterFn fn, void *ctx)
{
    switch (v.type) {
    case VAL_UNDEF:
        return;
    case VAL_RANGE: {
        size_t n = range_iterations(L, v.u.r, limit, sp);
        for (size_t i = 0; i < n; i++)
            fn(L, val_num(range_at(v.u.r, i)), ctx);
        return;
    }
    case VAL_VEC:
        for (size_t i = 0; i < v.u.v->count; i++)
            fn(L, v.u.v->items[i], ctx);
        return;
    case VAL_STR:
        for (size_t i = 0; i < v.u.s->len;) {
            size_t j = i + 1;
            while (j < v.u.s->len && ((unsigned char)v.u.s->s[j] & 0xC0) == 0x80)
                j++;
            Value c = val_str(L, v.u.s->s + i, j - i);
            fn(L, c, ctx);
            val_release(L, c);
            i = j;
        }
        return;
    default:
        fn(L, v, ctx);
        return;
    }
}

/* A comprehension for() is run level by level, one level per variable, the first
 * outermost.  Each level has one scope for all its iterations, whose variable is updated
 * in place, as in OpenSCAD: a function literal made in the body sees the last value. */
typedef struct ForCtx {
    const ArgList *args;
    size_t level;
    Env *env;           /* where this level's expression is evaluated */
    Env *it;            /* this level's loop scope */
    const Expr *body;
    Vec *out;
} ForCtx;

static void lc_for_level(Lang *L, ForCtx *c);

static void lc_for_item(Lang *L, Value item, void *vctx)
{
    ForCtx *c = vctx;
    const Arg *a = &c->args->items[c->level];
    if (a->name)
        env_set(L, c->it, a->name, val_retain(item));
    ForCtx next = *c;
    next.level++;
    next.env = c->it;
    lc_for_level(L, &next);
}

static void lc_for_level(Lang *L, ForCtx *c)
{
    if (c->level == c->args->count) {
        lc_expand(L, c->body, c->env, c->out);
        return;
    }
    const Arg *a = &c->args->items[c->level];
    Value v = eval_expr(L, a->expr, c->env);
    c->it = env_new(L, c->env, c->env, NULL);
    iterate_value(L, v, LC_MAX_ELEMENTS, a->expr->span, lc_for_item, c);
    env_release(L, c->it);
    val_release(L, v);
}

/* Sequential bindings into env, each seeing the ones before it (C-style for). */
static void bind_sequential(Lang *L, const ArgList *args, Env *env)
{
    for (size_t i = 0; i < args->count; i++) {
        const Arg *a = &args->items[i];
        Value v = eval_expr(L, a->expr, env);
        if (a->name)
            env_set(L, env, a->name, v);
        else
            val_release(L, v);
    }
}

/* Is args[i]'s name bound by an earlier entry of the same list? */
static bool named_before(const ArgList *args, size_t i)
{
    for (size_t k = 0; k < i; k++)
        if (args->items[k].name == args->items[i].name)
            return true;
    return false;
}

void bind_let(Lang *L, const ArgList *args, Env *env)
{
    for (size_t i = 0; i < args->count; i++) {
        const Arg *a = &args->items[i];
        Value v = eval_expr(L, a->expr, env);
        if (!a->name || named_before(args, i)) {
            Buf b;
            buf_init(&b, L);
            val_print(&b, v, true);
            if (a->name)
                warn(L, a->span, "Ignoring duplicate variable assignment %s = %s",
                     a->name->name, b.p);
            else
                warn(L, a->span, "Assignment without variable name %s", b.p);
            buf_fini(&b);
            val_release(L, v);
        } else {
            env_set(L, env, a->name, v);
        }
    }
}

/* for (init; cond; update) body: one scope for the whole loop, updated in place (so
 * closures see the final values), each update seeing the ones before it. */
static void lc_cfor(Lang *L, const Expr *e, Env *env, Vec *out)
{
    Env *it = env_new(L, env, env, NULL);
    bind_sequential(L, &e->u.cfor.init, it);
    for (size_t n = 0;; n++) {
        Value c = eval_expr(L, e->u.cfor.cond, it);
        bool go = val_truthy(c);
        val_release(L, c);
        if (!go)
            break;
        if (n >= CFOR_MAX_ITERATIONS) {
            env_release(L, it);
            lang_raise(L, e->span, "For loop counter exceeded limit");
        }
        lc_expand(L, e->u.cfor.body, it, out);
        bind_sequential(L, &e->u.cfor.update, it);
    }
    env_release(L, it);
}

static void push_each(Lang *L, Value v, void *ctx)
{
    vec_push(L, ctx, val_retain(v));
}

static void lc_expand(Lang *L, const Expr *e, Env *env, Vec *out)
{
    switch (e->kind) {
    case EX_LC_FOR: {
        ForCtx c = {&e->u.let.args, 0, env, NULL, e->u.let.body, out};
        lc_for_level(L, &c);
        return;
    }
    case EX_LC_CFOR:
        lc_cfor(L, e, env, out);
        return;
    case EX_LC_IF: {
        Value c = eval_expr(L, e->u.tern.cond, env);
        bool t = val_truthy(c);
        val_release(L, c);
        if (t)
            lc_expand(L, e->u.tern.then, env, out);
        else if (e->u.tern.els)
            lc_expand(L, e->u.tern.els, env, out);
        return;
    }
    case EX_LC_LET: {
        Env *le = env_new(L, env, env, NULL);
        bind_let(L, &e->u.let.args, le);
        lc_expand(L, e->u.let.body, le, out);
        env_release(L, le);
        return;
    }
    case EX_LC_EACH: {
        /* each applies to every element its operand generates: vectors, ranges and
           strings are spliced, undef vanishes, anything else is kept as it is */
        Value tmp = val_vec(L, 0);
        lc_expand(L, e->u.op.a, env, tmp.u.v);
        for (size_t i = 0; i < tmp.u.v->count; i++) {
            Value v = tmp.u.v->items[i];
            if (v.type == VAL_VEC || v.type == VAL_RANGE || v.type == VAL_STR)
                iterate_value(L, v, LC_MAX_ELEMENTS, e->u.op.a->span, push_each, out);
            else if (v.type != VAL_UNDEF)
                vec_push(L, out, val_retain(v));
        }
        val_release(L, tmp);
        return;
    }
    default:
        vec_push(L, out, eval_expr(L, e, env));
        return;
    }
}

static Value eval_vector(Lang *L, const Expr *e, Env *env)
{
    Value r = val_vec(L, e->u.vec.count);
    for (size_t i = 0; i < e->u.vec.count; i++) {
        const Expr *x = e->u.vec.items[i];
        if (x->kind >= EX_LC_FOR)
            lc_expand(L, x, env, r.u.v);
        else
            vec_push(L, r.u.v, eval_expr(L, x, env));
    }
    return r;
}

/* ---- calls ------------------------------------------------------------------------------- */

/* A value slot builtins have not read yet (see builtins.c); never a language value. */
static Value unread(void)
{
    Value v = val_undef();
    v.type = OBJ_ENV;
    v.u.o = NULL;
    return v;
}

/* The arguments' names and places, their values all `fill`: in one tracked block. */
static void callargs_alloc(Lang *L, const ArgList *args, Span call, Value fill, CallArgs *out)
{
    size_t n = args->count;
    out->count = 0;
    out->call = call;
    out->names = NULL;
    out->vals = NULL;
    out->spans = NULL;
    if (!n)
        return;
    char *mem = tracked_alloc(L, n * (sizeof *out->vals + sizeof *out->names +
                                      sizeof *out->spans));
    out->vals = (Value *)mem;  /* values first: the block is aligned for them */
    out->names = (const Atom **)(mem + n * sizeof *out->vals);
    out->spans = (Span *)(mem + n * (sizeof *out->vals + sizeof *out->names));
    for (size_t i = 0; i < n; i++) {
        out->names[i] = args->items[i].name;
        out->spans[i] = args->items[i].expr->span;
        out->vals[i] = fill;
    }
    out->count = n;
}

void callargs_eval(Lang *L, const ArgList *args, Env *env, Span call, CallArgs *out)
{
    callargs_alloc(L, args, call, val_undef(), out);
    for (size_t i = 0; i < out->count; i++)
        out->vals[i] = eval_expr(L, args->items[i].expr, env);
}

void callargs_fini(Lang *L, CallArgs *a)
{
    for (size_t i = 0; i < a->count; i++)
        if (a->vals[i].type != OBJ_ENV)  /* an argument never read holds nothing */
            val_release(L, a->vals[i]);
    tracked_free(L, a->vals);
    a->count = 0;
    a->vals = NULL;
}

/* Is parameter k given by an argument of a (by position, or by its name)? */
static bool param_given(const ParamList *p, const CallArgs *a, size_t k)
{
    size_t pos = 0;
    for (size_t i = 0; i < a->count; i++)
        if (a->names[i] ? a->names[i] == p->items[k].name : pos++ == k)
            return true;
    return false;
}

/* Binds call arguments to parameters in env as OpenSCAD 2021.01 does: every parameter's
 * default first, in order (evaluated even where an argument is given, so a default's echo
 * runs on every call, and a parameter named twice takes its last default); then the
 * arguments in the call's order, each over what is there: a positional one takes the next
 * parameter (m(a = 1, 2) gives a = 2, silently), a named one its own and warns when an
 * earlier argument gave that name (m(1, a = 2) gives 2, warning).  Defaults are evaluated
 * as OpenSCAD evaluates them: normal names in the defining scope, $-names in the caller's,
 * so neither the other parameters nor the call's own $-arguments are seen.  (A literal
 * default that an argument overrides shows nothing and is skipped: Param.silent.) */
void bind_params(Lang *L, const ParamList *p, CallArgs *a, Env *env, const char *what,
                 const Atom *fname)
{
    (void)what;
    (void)fname;
    Env *defaults = NULL;
    for (size_t k = 0; k < p->count; k++) {
        const Param *q = &p->items[k];
        if (q->def && q->silent && param_given(p, a, k))
            continue;  /* the argument's value, set below; evaluating it would show nothing */
        if (q->def && !defaults)
            defaults = env_new(L, env->parent, env->dyn, NULL);
        env_set(L, env, q->name, q->def ? eval_expr(L, q->def, defaults) : val_undef());
    }
    env_release(L, defaults);
    size_t pos = 0;
    bool too_many = false;
    for (size_t i = 0; i < a->count; i++) {
        const Atom *n = a->names[i];
        if (!n) {
            if (pos < p->count)
                env_set(L, env, p->items[pos++].name, val_retain(a->vals[i]));
            else
                too_many = true;
            continue;
        }
        size_t k = 0;
        while (k < p->count && p->items[k].name != n)
            k++;
        if (k == p->count && !n->dollar) {
            warn(L, a->spans[i], "variable %s not specified as parameter", n->name);
            continue;
        }
        /* given before: by name, or by position (the positional ones so far took the first
           parameters, so a named one among those was given) */
        bool again = k < p->count && k < pos;
        for (size_t j = 0; j < i && !again; j++)
            again = a->names[j] == n;
        if (again)
            warn(L, a->call, "argument %s supplied more than once", n->name);
        env_set(L, env, n, val_retain(a->vals[i]));
    }
    if (too_many)
        warn(L, a->call, "Too many unnamed arguments supplied");
}

/* Stack and depth guard for every nested call. */
static void check_depth(Lang *L, const char *kind, const Atom *name, Span sp)
{
    char here;
    size_t used = (size_t)(L->stack_base > &here ? L->stack_base - &here : &here - L->stack_base);
    if (L->depth >= L->max_depth || used > L->stack_budget)
        lang_raise(L, sp, "Recursion detected calling %s '%s'", kind, name->name);
}

/* What a call resolves to: a user function (params, body, defining scope) or nothing. */
typedef struct Callee {
    const ParamList *params;
    const Expr *body;
    Env *def;            /* borrowed, unless fresh */
    bool fresh;          /* def is a used file's new scope for this call (env_find_func) */
    const Atom *name;
    Value hold;          /* keeps a closure alive while it runs */
} Callee;

static const Atom *anon_name(Lang *L)
{
    const Atom *a = atom_intern(&L->atoms, "function literal", 16);
    if (!a)
        lang_oom(L, (Span){0});
    return a;
}

/* Resolves the callee of call e without evaluating arguments.  Returns true for a user
 * function or closure (filled into c); false otherwise, with *fval set to an evaluated
 * non-function callee (or undef) when the callee is an expression. */
static bool resolve(Lang *L, const Expr *e, Env *env, Callee *c)
{
    c->hold = val_undef();
    c->fresh = false;
    const Atom *name = e->u.call.name;
    if (name) {
        Binding *b = env_lookup(env, name);
        if (b && b->v.type == VAL_FUNC) {
            c->hold = val_retain(b->v);
        } else {
            Env *def;
            const FuncDef *f = env_find_func(L, env, name, &def, &c->fresh);
            if (!f)
                return false;
            c->params = &f->params;
            c->body = f->body;
            c->def = def;
            c->name = name;
            return true;
        }
    } else {
        c->hold = eval_expr(L, e->u.call.callee, env);
        if (c->hold.type != VAL_FUNC)
            return false;
    }
    const Closure *cl = c->hold.u.f;
    c->params = &cl->lit->u.func.params;
    c->body = cl->lit->u.func.body;
    c->def = cl->env;
    c->name = name ? name : anon_name(L);
    return true;
}

static void do_echo(Lang *L, const ArgList *args, Env *env, Span sp);
static void do_assert(Lang *L, const ArgList *args, Env *env, Span sp);

/* The nearest scope along the dynamic chain that a callee can see anything of: one with
 * a $-variable, or a module's.  A tail call links to it rather than to the scope it
 * replaces, so a long loop does not keep every finished scope alive. */
static Env *dyn_anchor(Env *e)
{
    for (;;) {
        bool dollar = e->is_module;
        for (size_t i = 0; i < e->count && !dollar; i++)
            dollar = e->vars[i].name->dollar;
        if (dollar || !e->dyn)
            return e;
        e = e->dyn;
    }
}

/* Runs a user function.  Tail positions (the branches of ?:, the bodies of let, assert and
 * echo) are followed in a loop; a call there to the function itself loops too, at most
 * TAIL_MAX_ITERATIONS times, as OpenSCAD 2021.01 does, so a tail-recursive function never
 * grows the C stack.  A call to another function is an ordinary call. */
/* One step through a tail position: *e becomes the branch of ?: taken, or the body of let
 * (whose scope replaces *cur), assert or echo (possibly NULL: undef).  Returns false,
 * leaving *e alone, when it is no such form. */
static bool tail_step(Lang *L, const Expr **e, Env **cur)
{
    const Expr *x = *e;
    switch (x->kind) {
    case EX_TERNARY: {
        Value v = eval_expr(L, x->u.tern.cond, *cur);
        bool t = val_truthy(v);
        val_release(L, v);
        *e = t ? x->u.tern.then : x->u.tern.els;
        return true;
    }
    case EX_LET: {
        Env *le = env_new(L, *cur, *cur, NULL);
        bind_let(L, &x->u.let.args, le);
        env_release(L, *cur);
        *cur = le;
        break;
    }
    case EX_ASSERT:
        do_assert(L, &x->u.let.args, *cur, x->span);
        break;
    case EX_ECHO:
        do_echo(L, &x->u.let.args, *cur, x->span);
        break;
    default:
        return false;
    }
    *e = x->u.let.body;
    return true;
}

static Value invoke(Lang *L, Callee *c, CallArgs *args, Env *caller, Span call)
{
    check_depth(L, "function", c->name, call);
    Frame fr = {"function", c->name, call, L->frame};
    L->frame = &fr;
    L->depth++;
    Env *cur = env_new(L, c->def, c->fresh ? c->def : caller, NULL);
    if (c->fresh)
        env_release(L, c->def);  /* cur holds it now */
    bind_params(L, c->params, args, cur, "function", c->name);
    callargs_fini(L, args);
    const Expr *e = c->body;
    Value result = val_undef();
    size_t loops = 0;
    Callee next;
    for (;;) {
        if (!e)
            break;  /* assert() or echo() without a body: undef */
        if (tail_step(L, &e, &cur))
            continue;
        /* a named call: another function is an ordinary call, itself loops */
        if (e->kind != EX_CALL || !e->u.call.name || !resolve(L, e, cur, &next)) {
            if (e->kind == EX_CALL && e->u.call.name)
                val_release(L, next.hold);
            result = eval_expr(L, e, cur);  /* other callees would run twice */
            break;
        }
        CallArgs na;
        callargs_eval(L, &e->u.call.args, cur, e->span, &na);
        if (next.body != c->body || next.def != c->def) {
            result = invoke(L, &next, &na, cur, e->span);
            break;
        }
        if (++loops > TAIL_MAX_ITERATIONS)
            lang_raise(L, e->span, "Recursion detected calling function '%s'", c->name->name);
        /* the new scope replaces this one: neither the C stack nor the chain of scopes grows */
        Env *fe = env_new(L, next.def, dyn_anchor(cur), NULL);
        val_release(L, next.hold);
        bind_params(L, c->params, &na, fe, "function", c->name);
        callargs_fini(L, &na);
        env_release(L, cur);
        cur = fe;
        e = c->body;
    }
    env_release(L, cur);
    val_release(L, c->hold);
    L->depth--;
    L->frame = fr.up;
    return result;
}

/* Defined in builtins.c: calls builtin name with the arguments in a unread (their
 * expressions args, evaluated in env when first read).  (To be declared in interp.h.) */
bool builtin_call_lazy(Lang *L, const Atom *name, CallArgs *a, const ArgList *args, Env *env,
                       Value *out);

static Value eval_call(Lang *L, const Expr *e, Env *env)
{
    Callee c;
    if (resolve(L, e, env, &c)) {
        CallArgs a;
        callargs_eval(L, &e->u.call.args, env, e->span, &a);
        return invoke(L, &c, &a, env, e->span);
    }
    const Atom *name = e->u.call.name;
    if (name) {
        Value out;
        if (!builtin_call(L, name, NULL, env, &out)) {
            /* unknown: its arguments are not even evaluated, as in OpenSCAD */
            warn(L, e->span, "Ignoring unknown function '%s'", name->name);
            return val_undef();
        }
        CallArgs a;
        callargs_alloc(L, &e->u.call.args, e->span, unread(), &a);
        builtin_call_lazy(L, name, &a, &e->u.call.args, env, &out);
        callargs_fini(L, &a);
        return out;
    }
    warn(L, e->span, "Can't call function on %s", val_type_name(c.hold.type));
    val_release(L, c.hold);
    return val_undef();
}

/* ---- echo and assert --------------------------------------------------------------------- */

/* The text echo() prints for its arguments: name = value, separated by ", ". */
static void echo_text(Lang *L, const CallArgs *a, Buf *b)
{
    (void)L;
    for (size_t i = 0; i < a->count; i++) {
        if (i)
            buf_add(b, ", ", 2);
        if (a->names[i]) {
            buf_puts(b, a->names[i]->name);
            buf_add(b, " = ", 3);
        }
        val_print(b, a->vals[i], true);
    }
}

static void do_echo(Lang *L, const ArgList *args, Env *env, Span sp)
{
    CallArgs a;
    callargs_eval(L, args, env, sp, &a);
    Buf b;
    buf_init(&b, L);
    buf_add(&b, "", 0);
    echo_text(L, &a, &b);
    callargs_fini(L, &a);
    diag_at(L, LANG_ECHO, sp, "%s", b.p);
    buf_fini(&b);
}

/* Which arguments of assert() are its condition and its message: by position, then by
 * name, the last winning; *ci and *mi are SIZE_MAX when missing.  Warns as for any call. */
static void assert_params(Lang *L, const CallArgs *a, size_t *ci, size_t *mi)
{
    size_t pos = 0;
    bool too_many = false;
    *ci = *mi = SIZE_MAX;
    for (size_t i = 0; i < a->count; i++) {
        size_t *slot;
        const Atom *n = a->names[i];
        if (!n) {
            if (pos >= 2) {
                too_many = true;
                continue;
            }
            slot = pos++ == 0 ? ci : mi;
        } else if (!strcmp(n->name, "condition") || !strcmp(n->name, "message")) {
            slot = n->name[0] == 'c' ? ci : mi;
            if (*slot != SIZE_MAX)
                warn(L, a->call, "argument %s supplied more than once", n->name);
        } else {
            warn(L, a->spans[i], "variable %s not specified as parameter", n->name);
            continue;
        }
        *slot = i;
    }
    if (too_many)
        warn(L, a->call, "Too many unnamed arguments supplied");
}

/* assert(condition, message): on failure OpenSCAD's error, with the condition re-printed
 * and the message unless it is undef; no condition at all is an unknown variable. */
static void do_assert(Lang *L, const ArgList *args, Env *env, Span sp)
{
    CallArgs a;
    callargs_eval(L, args, env, sp, &a);
    size_t ci, mi;
    assert_params(L, &a, &ci, &mi);
    if (ci == SIZE_MAX)
        warn(L, sp, "Ignoring unknown variable 'condition'");
    bool ok = ci != SIZE_MAX && val_truthy(a.vals[ci]);
    if (ok) {
        callargs_fini(L, &a);
        return;
    }
    Buf b;
    buf_init(&b, L);
    buf_puts(&b, "Assertion");
    if (ci != SIZE_MAX) {
        buf_puts(&b, " '");
        expr_print(&b, args->items[ci].expr);
        buf_puts(&b, "'");
    }
    buf_puts(&b, " failed");
    if (mi != SIZE_MAX && a.vals[mi].type != VAL_UNDEF) {
        buf_puts(&b, ": ");
        val_print(&b, a.vals[mi], true);
    }
    callargs_fini(L, &a);
    /* the message must outlive the unwinding: copy it to the stack */
    char msg[1024];
    snprintf(msg, sizeof msg, "%s", b.p);
    buf_fini(&b);
    lang_raise(L, sp, "%s", msg);
}

void exec_echo(Lang *L, const ArgList *args, Env *env, Span sp) { do_echo(L, args, env, sp); }
void exec_assert(Lang *L, const ArgList *args, Env *env, Span sp) { do_assert(L, args, env, sp); }

/* ---- the expression switch --------------------------------------------------------------- */

Value eval_expr(Lang *L, const Expr *e, Env *env)
{
    switch (e->kind) {
    case EX_NUM: return val_num(e->u.num);
    case EX_STR: return val_str(L, e->u.str.s, e->u.str.len);
    case EX_BOOL: return val_bool(e->u.b);
    case EX_UNDEF: return val_undef();
    case EX_VAR: {
        Binding *b = env_lookup(env, e->u.var);
        if (b)
            return val_retain(b->v);
        warn(L, e->span, "Ignoring unknown variable '%s'", e->u.var->name);
        return val_undef();
    }
    case EX_VEC: return eval_vector(L, e, env);
    case EX_RANGE: return eval_range(L, e, env);
    case EX_UNARY: {
        Value a = eval_expr(L, e->u.op.a, env);
        Value r;
        if (e->u.op.op == TOK_BANG)
            r = val_bool(!val_truthy(a));
        else if (e->u.op.op == TOK_PLUS)
            return a;
        else
            r = negate(L, a, e->span, false);
        val_release(L, a);
        return r;
    }
    case EX_BINARY: {  /* OpenSCAD evaluates the right operand first */
        Value b = eval_expr(L, e->u.op.b, env);
        Value a = eval_expr(L, e->u.op.a, env);
        Value r = arith(L, e->u.op.op, a, b, e->span, false);
        val_release(L, a);
        val_release(L, b);
        return r;
    }
    case EX_AND:
    case EX_OR: {
        Value a = eval_expr(L, e->u.op.a, env);
        bool t = val_truthy(a);
        val_release(L, a);
        if (t == (e->kind == EX_OR))
            return val_bool(t);
        Value b = eval_expr(L, e->u.op.b, env);
        t = val_truthy(b);
        val_release(L, b);
        return val_bool(t);
    }
    case EX_TERNARY: {
        Value c = eval_expr(L, e->u.tern.cond, env);
        bool t = val_truthy(c);
        val_release(L, c);
        return eval_expr(L, t ? e->u.tern.then : e->u.tern.els, env);
    }
    case EX_CALL: return eval_call(L, e, env);
    case EX_INDEX: {  /* the index first, as in OpenSCAD */
        Value i = eval_expr(L, e->u.index.idx, env);
        Value o = eval_expr(L, e->u.index.obj, env);
        Value r = index_value(L, o, i);
        val_release(L, o);
        val_release(L, i);
        return r;
    }
    case EX_MEMBER: {
        Value o = eval_expr(L, e->u.member.obj, env);
        Value r = member(L, o, e->u.member.name);
        val_release(L, o);
        return r;
    }
    case EX_FUNC: return val_closure(L, e, env);
    case EX_LET: {
        Env *le = env_new(L, env, env, NULL);
        bind_let(L, &e->u.let.args, le);
        Value r = eval_expr(L, e->u.let.body, le);
        env_release(L, le);
        return r;
    }
    case EX_ASSERT:
    case EX_ECHO:
        if (e->kind == EX_ASSERT)
            do_assert(L, &e->u.let.args, env, e->span);
        else
            do_echo(L, &e->u.let.args, env, e->span);
        return e->u.let.body ? eval_expr(L, e->u.let.body, env) : val_undef();
    default: {
        /* a comprehension clause outside a vector: OpenSCAD makes it a one-level list */
        Value r = val_vec(L, 0);
        lc_expand(L, e, env, r.u.v);
        return r;
    }
    }
}
