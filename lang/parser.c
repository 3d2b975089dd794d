/* parser.c - tokens -> syntax tree: a recursive-descent parser for OpenSCAD 2021.01.
 * Second stage of the pipeline.  Recovers from errors in panic mode (resynchronising at a
 * statement boundary), reports at most 20 errors, and sorts each scope's statements into a
 * Block for the evaluator.  `include <f>` is expanded here, in place.
 *
 * Grammar (EBNF; terminals quoted):
 *   file        = { statement } EOF
 *   statement   = ";" | "{" { statement } "}" | assignment | moddef | funcdef
 *               | "include" PATH | "use" PATH | instantiation
 *   assignment  = name "=" expr ";"
 *   moddef      = "module" name "(" params ")" statement
 *   funcdef     = "function" name "(" params ")" "=" expr ";"
 *   params      = [ param { "," param } [ "," ] ]      param = name [ "=" expr ]
 *   instantiation = { "!" | "#" | "%" | "*" } ( ifstmt | call )
 *   ifstmt      = "if" "(" expr ")" child [ "else" child ]
 *   call        = modname "(" args ")" child           modname = name | for | let | echo | assert | each
 *   child       = ";" | "{" { statement } "}" | instantiation
 *   args        = [ arg { "," arg } ]                   arg = [ name "=" ] expr
 *   expr        = "function" "(" params ")" expr | "let" "(" args ")" expr
 *               | ("assert" | "echo") "(" args ")" [ expr ] | ternary
 *   ternary     = or [ "?" expr ":" expr ]
 *   or          = and { "||" and }          and = equality { "&&" equality }
 *   equality    = compare { ("==" | "!=") compare }
 *   compare     = sum { ("<" | "<=" | ">" | ">=") sum }
 *   sum         = product { ("+" | "-") product }
 *   product     = unary { ("*" | "/" | "%") unary }
 *   unary       = ("+" | "-" | "!") unary | power
 *   power       = postfix [ "^" unary ]                 (right-associative)
 *   postfix     = primary { "(" args ")" | "[" expr "]" | "." name }
 *   primary     = NUMBER | STRING | "true" | "false" | "undef" | name | "(" expr ")"
 *               | "[" expr ":" expr [ ":" expr ] "]" | "[" [ element { "," element } [ "," ] ] "]"
 *   element     = "for" "(" args ")" element | "for" "(" args ";" expr ";" args ")" element
 *               | "if" "(" expr ")" element [ "else" element ] | "let" "(" args ")" element
 *               | "each" element | "(" element ")" | expr
 */
#include "interp.h"

#include <stdlib.h>
#include <string.h>

enum { MAX_ERRORS = 20, MAX_INCLUDE_DEPTH = 64, MAX_NESTING = 2000 };

/* Statements of one scope as written, before sorting into a Block. */
typedef struct RawBlock {
    size_t nassigns, capassigns, nfuncs, capfuncs, nmods, capmods, ninsts, capinsts;
    size_t nuses, capuses;
    Assign *assigns;
    FuncDef **funcs;
    ModDef **mods;
    Inst **insts;
    UseRef *uses;
} RawBlock;

typedef struct Parser {
    Lang *L;
    Lexer lx;
    Token cur, prev;
    bool panic;
    uint32_t file;
    int include_depth;
    int nesting;
} Parser;

/* ---- helpers ----------------------------------------------------------------------------- */

static void *palloc(Parser *p, size_t n)
{
    void *q = csg_arena_alloc(&p->L->parse, n);
    if (!q)
        lang_oom(p->L, p->cur.span);
    return q;
}

/* Appends item (elem bytes) to an arena array, doubling its capacity. */
static void push(Parser *p, void **items, size_t *count, size_t *cap, size_t elem,
                 const void *item)
{
    if (*count == *cap) {
        size_t ncap = *cap ? *cap * 2 : 4;
        void *n = palloc(p, ncap * elem);
        if (*count)
            memcpy(n, *items, *count * elem);
        *items = n;
        *cap = ncap;
    }
    memcpy((char *)*items + *count * elem, item, elem);
    (*count)++;
}
#define PUSH(p, arr, cnt, cap, item) \
    push((p), (void **)&(arr), &(cnt), &(cap), sizeof *(arr), &(item))

static void error_at(Parser *p, Span sp, const char *fmt, const char *arg)
{
    if (p->panic || p->L->stop_parsing)
        return;
    p->panic = true;
    diag_at(p->L, LANG_ERROR, sp, fmt, arg);
    if (p->L->nerrors >= MAX_ERRORS) {
        diag_at(p->L, LANG_NOTE, sp, "too many errors; stopping");
        p->L->stop_parsing = true;
    }
}

static void advance(Parser *p)
{
    p->prev = p->cur;
    for (;;) {
        p->cur = lex_next(&p->lx);
        if (p->cur.kind != TOK_ERROR)
            break;
        error_at(p, p->cur.span, "%s", p->cur.text);
    }
}

static bool check(const Parser *p, TokKind k) { return p->cur.kind == k; }

static bool match(Parser *p, TokKind k)
{
    if (!check(p, k))
        return false;
    advance(p);
    return true;
}

/* The error for an unexpected token: "expected X before Y". */
static void error_expected(Parser *p, const char *what)
{
    char msg[200];
    const Token *t = &p->cur;
    if (t->kind == TOK_EOF)
        snprintf(msg, sizeof msg, "expected %s at end of input", what);
    else if (t->kind == TOK_IDENT || t->kind == TOK_NUMBER)
        snprintf(msg, sizeof msg, "expected %s before '%.*s'", what,
                 (int)(t->len > 40 ? 40 : t->len), t->text);
    else if (t->kind == TOK_STRING)
        snprintf(msg, sizeof msg, "expected %s before a string", what);
    else
        snprintf(msg, sizeof msg, "expected %s before %s", what, lex_tok_name(t->kind));
    error_at(p, t->span, "%s", msg);
}

static void expect(Parser *p, TokKind k, const char *what)
{
    if (!match(p, k))
        error_expected(p, what);
}

/* Expects the closer of a delimiter opened at `open`; adds a note at the opener. */
static void expect_close(Parser *p, TokKind k, Span open)
{
    if (match(p, k))
        return;
    bool was = p->panic;
    error_expected(p, lex_tok_name(k));
    if (!was && !p->L->stop_parsing)
        diag_at(p->L, LANG_NOTE, open, "to match this %s",
                lex_tok_name(k == TOK_RPAREN ? TOK_LPAREN
                             : k == TOK_RBRACKET ? TOK_LBRACKET : TOK_LBRACE));
}

static const Atom *intern_tok(Parser *p, const Token *t)
{
    const Atom *a = atom_intern(&p->L->atoms, t->text, t->len);
    if (!a)
        lang_oom(p->L, t->span);
    return a;
}

static Span span_to(Span a, Span b)
{
    if (a.line == b.line && b.off >= a.off)
        a.len = b.off + b.len - a.off;
    return a;
}

static Expr *new_expr(Parser *p, ExprKind k, Span sp)
{
    Expr *e = palloc(p, sizeof *e);
    e->kind = k;
    e->span = sp;
    return e;
}

/* ---- expressions ------------------------------------------------------------------------- */

static Expr *expr(Parser *p);
static Expr *element(Parser *p);

static void enter(Parser *p)
{
    if (++p->nesting > MAX_NESTING) {
        error_at(p, p->cur.span, "%s", "expression nested too deeply");
        p->L->stop_parsing = true;
    }
}

/* args = [ arg { "," arg } ] ; the caller has consumed "(" and expects ")" after. */
static ArgList args(Parser *p, bool allow_semi_end)
{
    ArgList l = {0};
    size_t cap = 0;
    if (check(p, TOK_RPAREN) || (allow_semi_end && check(p, TOK_SEMI)))
        return l;
    for (;;) {
        Arg a = {0};
        a.span = p->cur.span;
        if ((check(p, TOK_IDENT)) ) {
            Lexer save = p->lx;
            Token t = p->cur, pv = p->prev;
            advance(p);
            if (check(p, TOK_ASSIGN)) {
                a.name = intern_tok(p, &t);
                advance(p);
            } else {
                p->lx = save;
                p->cur = t;
                p->prev = pv;
            }
        }
        a.expr = expr(p);
        a.span = span_to(a.span, p->prev.span);
        PUSH(p, l.items, l.count, cap, a);
        if (!match(p, TOK_COMMA))
            break;
        if (p->L->stop_parsing)
            break;
    }
    return l;
}

/* params = [ param { "," param } [","] ] */
static ParamList params(Parser *p)
{
    ParamList l = {0};
    size_t cap = 0;
    while (check(p, TOK_IDENT)) {
        Param q = {0};
        q.span = p->cur.span;
        q.name = intern_tok(p, &p->cur);
        advance(p);
        if (match(p, TOK_ASSIGN))
            q.def = expr(p);
        PUSH(p, l.items, l.count, cap, q);
        if (!match(p, TOK_COMMA))
            break;
    }
    return l;
}

static bool starts_expr(TokKind k)
{
    switch (k) {
    case TOK_NUMBER: case TOK_STRING: case TOK_IDENT: case TOK_TRUE: case TOK_FALSE:
    case TOK_UNDEF: case TOK_LPAREN: case TOK_LBRACKET: case TOK_PLUS: case TOK_MINUS:
    case TOK_BANG: case TOK_FUNCTION: case TOK_LET: case TOK_ASSERT: case TOK_ECHO:
        return true;
    default:
        return false;
    }
}

/* "(" args ")" after let/assert/echo/for */
static ArgList paren_args(Parser *p)
{
    Span open = p->cur.span;
    expect(p, TOK_LPAREN, "'('");
    ArgList a = args(p, false);
    expect_close(p, TOK_RPAREN, open);
    return a;
}

static Expr *vector(Parser *p)
{
    Span open = p->prev.span;
    Expr *e = new_expr(p, EX_VEC, open);
    if (match(p, TOK_RBRACKET)) {
        e->span = span_to(open, p->prev.span);
        return e;
    }
    Expr *first = element(p);
    if (first->kind < EX_LC_FOR && match(p, TOK_COLON)) {
        Expr *r = new_expr(p, EX_RANGE, open);
        r->u.range.begin = first;
        Expr *second = expr(p);
        if (match(p, TOK_COLON)) {
            r->u.range.step = second;
            r->u.range.end = expr(p);
        } else {
            r->u.range.end = second;
        }
        expect_close(p, TOK_RBRACKET, open);
        r->span = span_to(open, p->prev.span);
        return r;
    }
    size_t cap = 0;
    PUSH(p, e->u.vec.items, e->u.vec.count, cap, first);
    while (match(p, TOK_COMMA) && !check(p, TOK_RBRACKET) && !p->L->stop_parsing) {
        Expr *x = element(p);
        PUSH(p, e->u.vec.items, e->u.vec.count, cap, x);
    }
    for (size_t i = 0; i < e->u.vec.count; i++)
        if (e->u.vec.items[i]->kind >= EX_LC_FOR)
            e->u.vec.has_lc = true;
    expect_close(p, TOK_RBRACKET, open);
    e->span = span_to(open, p->prev.span);
    return e;
}

/* element: a list-comprehension clause or an expression */
static Expr *element(Parser *p)
{
    Span sp = p->cur.span;
    enter(p);
    Expr *e;
    if (match(p, TOK_FOR)) {
        Span open = p->cur.span;
        expect(p, TOK_LPAREN, "'('");
        ArgList init = args(p, true);
        if (match(p, TOK_SEMI)) {
            e = new_expr(p, EX_LC_CFOR, sp);
            e->u.cfor.init = init;
            e->u.cfor.cond = expr(p);
            expect(p, TOK_SEMI, "';'");
            e->u.cfor.update = args(p, false);
        } else {
            e = new_expr(p, EX_LC_FOR, sp);
            e->u.let.args = init;
        }
        expect_close(p, TOK_RPAREN, open);
        Expr *body = element(p);
        if (e->kind == EX_LC_CFOR)
            e->u.cfor.body = body;
        else
            e->u.let.body = body;
    } else if (match(p, TOK_IF)) {
        e = new_expr(p, EX_LC_IF, sp);
        Span open = p->cur.span;
        expect(p, TOK_LPAREN, "'('");
        e->u.tern.cond = expr(p);
        expect_close(p, TOK_RPAREN, open);
        e->u.tern.then = element(p);
        if (match(p, TOK_ELSE))
            e->u.tern.els = element(p);
    } else if (match(p, TOK_LET)) {
        e = new_expr(p, EX_LC_LET, sp);
        e->u.let.args = paren_args(p);
        e->u.let.body = element(p);
    } else if (match(p, TOK_EACH)) {
        e = new_expr(p, EX_LC_EACH, sp);
        e->u.op.a = element(p);
    } else {
        e = expr(p);
    }
    p->nesting--;
    return e;
}

static Expr *primary(Parser *p)
{
    Token t = p->cur;
    Expr *e;
    switch (t.kind) {
    case TOK_NUMBER:
        advance(p);
        e = new_expr(p, EX_NUM, t.span);
        e->u.num = t.num;
        return e;
    case TOK_STRING:
        advance(p);
        e = new_expr(p, EX_STR, t.span);
        e->u.str.s = t.text;
        e->u.str.len = t.len;
        return e;
    case TOK_TRUE:
    case TOK_FALSE:
        advance(p);
        e = new_expr(p, EX_BOOL, t.span);
        e->u.b = t.kind == TOK_TRUE;
        return e;
    case TOK_UNDEF:
        advance(p);
        return new_expr(p, EX_UNDEF, t.span);
    case TOK_IDENT:
        advance(p);
        e = new_expr(p, EX_VAR, t.span);
        e->u.var = intern_tok(p, &t);
        return e;
    case TOK_LPAREN:
        advance(p);
        e = expr(p);
        expect_close(p, TOK_RPAREN, t.span);
        return e;
    case TOK_LBRACKET:
        advance(p);
        return vector(p);
    default:
        error_expected(p, "an expression");
        return new_expr(p, EX_UNDEF, t.span);
    }
}

static Expr *postfix(Parser *p)
{
    Expr *e = primary(p);
    for (;;) {
        Span sp = p->cur.span;
        if (match(p, TOK_LPAREN)) {
            Expr *c = new_expr(p, EX_CALL, e->span);
            c->u.call.callee = e;
            if (e->kind == EX_VAR)
                c->u.call.name = e->u.var;
            c->u.call.args = args(p, false);
            expect_close(p, TOK_RPAREN, sp);
            c->span = span_to(e->span, p->prev.span);
            e = c;
        } else if (match(p, TOK_LBRACKET)) {
            Expr *x = new_expr(p, EX_INDEX, e->span);
            x->u.index.obj = e;
            x->u.index.idx = expr(p);
            expect_close(p, TOK_RBRACKET, sp);
            x->span = span_to(e->span, p->prev.span);
            e = x;
        } else if (match(p, TOK_DOT)) {
            Expr *m = new_expr(p, EX_MEMBER, e->span);
            m->u.member.obj = e;
            if (check(p, TOK_IDENT)) {
                m->u.member.name = intern_tok(p, &p->cur);
                advance(p);
            } else {
                error_expected(p, "a member name after '.'");
            }
            m->span = span_to(e->span, p->prev.span);
            e = m;
        } else {
            return e;
        }
    }
}

static Expr *unary(Parser *p);

static Expr *binary(Parser *p, TokKind op, Expr *a, Expr *b, ExprKind k)
{
    Expr *e = new_expr(p, k, a->span);
    e->u.op.op = op;
    e->u.op.a = a;
    e->u.op.b = b;
    e->span = span_to(a->span, p->prev.span);
    return e;
}

static Expr *power(Parser *p)
{
    Expr *e = postfix(p);
    if (match(p, TOK_CARET))
        e = binary(p, TOK_CARET, e, unary(p), EX_BINARY);
    return e;
}

static Expr *unary(Parser *p)
{
    Token t = p->cur;
    if (match(p, TOK_MINUS) || match(p, TOK_PLUS) || match(p, TOK_BANG)) {
        enter(p);
        Expr *a = unary(p);
        p->nesting--;
        Expr *e = new_expr(p, EX_UNARY, t.span);
        e->u.op.op = t.kind;
        e->u.op.a = a;
        e->span = span_to(t.span, p->prev.span);
        return e;
    }
    return power(p);
}

/* Binary levels, lowest first; each is left-associative. */
static const TokKind levels[][5] = {
    {TOK_OR}, {TOK_AND}, {TOK_EQ, TOK_NE}, {TOK_LT, TOK_LE, TOK_GT, TOK_GE},
    {TOK_PLUS, TOK_MINUS}, {TOK_STAR, TOK_SLASH, TOK_PERCENT},
};
enum { NLEVELS = sizeof levels / sizeof levels[0] };

static Expr *level(Parser *p, int lv)
{
    if (lv == NLEVELS)
        return unary(p);
    Expr *e = level(p, lv + 1);
    for (;;) {
        TokKind k = p->cur.kind;
        bool hit = false;
        for (int i = 0; i < 5 && levels[lv][i]; i++)
            hit |= levels[lv][i] == k;
        if (!hit || k == TOK_EOF)
            return e;
        advance(p);
        Expr *b = level(p, lv + 1);
        e = binary(p, k, e, b, k == TOK_OR ? EX_OR : k == TOK_AND ? EX_AND : EX_BINARY);
    }
}

static Expr *expr(Parser *p)
{
    Span sp = p->cur.span;
    enter(p);
    Expr *e;
    if (match(p, TOK_FUNCTION)) {
        e = new_expr(p, EX_FUNC, sp);
        Span open = p->cur.span;
        expect(p, TOK_LPAREN, "'('");
        e->u.func.params = params(p);
        expect_close(p, TOK_RPAREN, open);
        e->u.func.body = expr(p);
    } else if (match(p, TOK_LET) || match(p, TOK_ASSERT) || match(p, TOK_ECHO)) {
        TokKind k = p->prev.kind;
        e = new_expr(p, k == TOK_LET ? EX_LET : k == TOK_ASSERT ? EX_ASSERT : EX_ECHO, sp);
        e->u.let.args = paren_args(p);
        if (k == TOK_LET || starts_expr(p->cur.kind))
            e->u.let.body = expr(p);
    } else {
        e = level(p, 0);
        if (match(p, TOK_QUESTION)) {
            Expr *t = new_expr(p, EX_TERNARY, e->span);
            t->u.tern.cond = e;
            t->u.tern.then = expr(p);
            expect(p, TOK_COLON, "':' in a conditional expression");
            t->u.tern.els = expr(p);
            e = t;
        }
    }
    e->span = span_to(sp, p->prev.span);
    p->nesting--;
    return e;
}

/* ---- statements -------------------------------------------------------------------------- */

static void statement(Parser *p, RawBlock *rb);
static Block *finish_block(Parser *p, RawBlock *rb);

/* Skips to a statement boundary after an error: past a ';' or before a '}' at this depth. */
static void synchronize(Parser *p)
{
    int depth = 0;
    p->panic = false;
    while (!check(p, TOK_EOF)) {
        if (check(p, TOK_SEMI) && depth == 0) {
            advance(p);
            return;
        }
        if (check(p, TOK_RBRACE)) {
            if (depth == 0)
                return;
            depth--;
            advance(p);
            if (depth == 0)
                return;
            continue;
        }
        if (check(p, TOK_LBRACE))
            depth++;
        if (depth == 0 && (check(p, TOK_MODULE) || check(p, TOK_FUNCTION)))
            return;
        advance(p);
    }
}

/* "{" { statement } "}" ; the caller saw "{". Statements go into rb. */
static void brace_body(Parser *p, RawBlock *rb, Span open)
{
    enter(p);
    while (!check(p, TOK_RBRACE) && !check(p, TOK_EOF) && !p->L->stop_parsing)
        statement(p, rb);
    expect_close(p, TOK_RBRACE, open);
    p->nesting--;
}

/* child = ";" | "{" { statement } "}" | instantiation ; returns NULL for ";" */
static Block *child(Parser *p, bool *empty)
{
    RawBlock rb = {0};
    *empty = false;
    if (match(p, TOK_SEMI)) {
        *empty = true;
        return NULL;
    }
    if (match(p, TOK_LBRACE)) {
        brace_body(p, &rb, p->prev.span);
    } else {
        enter(p);
        statement(p, &rb);
        p->nesting--;
    }
    return finish_block(p, &rb);
}

static bool is_modname(TokKind k)
{
    return k == TOK_IDENT || k == TOK_FOR || k == TOK_LET || k == TOK_ECHO ||
           k == TOK_ASSERT || k == TOK_EACH;
}

static void instantiation(Parser *p, RawBlock *rb)
{
    unsigned mods = 0;
    for (;;) {
        if (match(p, TOK_BANG)) mods |= MOD_ROOT;
        else if (match(p, TOK_HASH)) mods |= MOD_HIGHLIGHT;
        else if (match(p, TOK_PERCENT)) mods |= MOD_BACKGROUND;
        else if (match(p, TOK_STAR)) mods |= MOD_DISABLE;
        else break;
    }
    Inst *in = palloc(p, sizeof *in);
    in->modifiers = mods;
    in->span = p->cur.span;
    bool empty;
    if (match(p, TOK_IF)) {
        in->kind = INST_IF;
        Span open = p->cur.span;
        expect(p, TOK_LPAREN, "'(' after 'if'");
        in->cond = expr(p);
        expect_close(p, TOK_RPAREN, open);
        in->children = child(p, &empty);
        if (match(p, TOK_ELSE))
            in->els = child(p, &empty);
    } else if (is_modname(p->cur.kind)) {
        in->kind = INST_CALL;
        in->name = intern_tok(p, &p->cur);
        advance(p);
        Span open = p->cur.span;
        if (!match(p, TOK_LPAREN)) {
            error_expected(p, p->prev.kind == TOK_IDENT ? "'=' or '('" : "'('");
            return;
        }
        in->args = args(p, false);
        expect_close(p, TOK_RPAREN, open);
        if (p->panic)
            return;
        in->children = child(p, &empty);
    } else {
        error_expected(p, mods ? "a module call after a modifier" : "a statement");
        return;
    }
    PUSH(p, rb->insts, rb->ninsts, rb->capinsts, in);
}

static void include_file(Parser *p, RawBlock *rb, const Token *t)
{
    Lang *L = p->L;
    char *path = source_find(L, p->file, t->text);
    size_t len;
    const char *err = NULL;
    char *text = path ? source_read(L, path, &len, &err) : NULL;
    if (!text) {
        warn(L, t->span, "Can't open include file '%s'.", t->text);
        return;
    }
    if (p->include_depth >= MAX_INCLUDE_DEPTH) {
        csg_mem_free(L->mem, text, len + 1);
        error_at(p, t->span, "%s", "include nested too deeply (is a file including itself?)");
        return;
    }
    uint32_t f = source_add(L, path, t->text, text, len);
    L->sources[f]->included_from = p->file + 1;
    L->sources[f]->included_at = t->span;
    Parser sub = *p;
    sub.file = f;
    sub.include_depth = p->include_depth + 1;
    sub.panic = false;
    lex_init(&sub.lx, text, len, f, &L->parse);
    advance(&sub);
    while (!check(&sub, TOK_EOF) && !L->stop_parsing)
        statement(&sub, rb);
}

static void funcdef(Parser *p, RawBlock *rb)
{
    FuncDef *f = palloc(p, sizeof *f);
    f->span = p->cur.span;
    if (!check(p, TOK_IDENT)) {
        error_expected(p, "a function name");
        return;
    }
    f->name = intern_tok(p, &p->cur);
    advance(p);
    Span open = p->cur.span;
    expect(p, TOK_LPAREN, "'(' after the function name");
    f->params = params(p);
    expect_close(p, TOK_RPAREN, open);
    expect(p, TOK_ASSIGN, "'=' after the parameters");
    f->body = expr(p);
    expect(p, TOK_SEMI, "';' after the function definition");
    PUSH(p, rb->funcs, rb->nfuncs, rb->capfuncs, f);
}

static void moddef(Parser *p, RawBlock *rb)
{
    ModDef *m = palloc(p, sizeof *m);
    m->span = p->cur.span;
    if (!is_modname(p->cur.kind)) {
        error_expected(p, "a module name");
        return;
    }
    m->name = intern_tok(p, &p->cur);
    advance(p);
    Span open = p->cur.span;
    expect(p, TOK_LPAREN, "'(' after the module name");
    m->params = params(p);
    expect_close(p, TOK_RPAREN, open);
    if (p->panic)
        return;
    RawBlock body = {0};
    if (match(p, TOK_LBRACE))
        brace_body(p, &body, p->prev.span);
    else
        statement(p, &body);
    m->body = finish_block(p, &body);
    PUSH(p, rb->mods, rb->nmods, rb->capmods, m);
}

static void statement(Parser *p, RawBlock *rb)
{
    Token t = p->cur;
    switch (t.kind) {
    case TOK_SEMI:
        advance(p);
        return;
    case TOK_LBRACE:
        advance(p);
        brace_body(p, rb, t.span);  /* a bare block opens no scope */
        break;
    case TOK_MODULE:
        advance(p);
        moddef(p, rb);
        break;
    case TOK_FUNCTION:
        advance(p);
        funcdef(p, rb);
        break;
    case TOK_INCLUDE:
        advance(p);
        include_file(p, rb, &t);
        break;
    case TOK_USE: {
        advance(p);
        UseRef u = {0};
        u.span = t.span;
        u.path = source_find(p->L, p->file, t.text);
        if (!u.path)
            warn(p->L, t.span, "Can't open library '%s'.", t.text);
        else
            PUSH(p, rb->uses, rb->nuses, rb->capuses, u);
        break;
    }
    case TOK_IDENT: {
        /* name "=" : an assignment; otherwise an instantiation */
        Lexer save = p->lx;
        Token pv = p->prev;
        advance(p);
        if (match(p, TOK_ASSIGN)) {
            Assign a = {0};
            a.name = intern_tok(p, &t);
            a.span = t.span;
            a.expr = expr(p);
            a.expr_span = t.span;
            expect(p, TOK_SEMI, "';' after the assignment");
            PUSH(p, rb->assigns, rb->nassigns, rb->capassigns, a);
            break;
        }
        p->lx = save;
        p->cur = t;
        p->prev = pv;
        instantiation(p, rb);
        break;
    }
    default:
        instantiation(p, rb);
        break;
    }
    if (p->panic)
        synchronize(p);
}

/* Sorts a scope's statements into a Block: one assignment per name, at its first position,
 * with its last expression; OpenSCAD warns when a file overwrites its own variable. */
static Block *finish_block(Parser *p, RawBlock *rb)
{
    Lang *L = p->L;
    Block *b = palloc(p, sizeof *b);
    b->file = p->file;
    b->funcs = rb->funcs; b->nfuncs = rb->nfuncs;
    b->mods = rb->mods; b->nmods = rb->nmods;
    b->insts = rb->insts; b->ninsts = rb->ninsts;
    b->uses = rb->uses; b->nuses = rb->nuses;
    b->assigns = rb->nassigns ? palloc(p, rb->nassigns * sizeof *b->assigns) : NULL;
    /* names in small scopes are compared directly; large ones use a table of atoms */
    size_t n = 0, tcap = 0;
    size_t *table = NULL;
    if (rb->nassigns > 16) {
        tcap = 64;
        while (tcap < rb->nassigns * 2)
            tcap *= 2;
        table = palloc(p, tcap * sizeof *table);
    }
    for (size_t i = 0; i < rb->nassigns; i++) {
        const Assign *a = &rb->assigns[i];
        size_t j = n;
        if (table) {
            size_t h = a->name->hash & (tcap - 1);
            while (table[h] && b->assigns[table[h] - 1].name != a->name)
                h = (h + 1) & (tcap - 1);
            if (table[h])
                j = table[h] - 1;
            else
                table[h] = n + 1;
        } else {
            for (j = 0; j < n && b->assigns[j].name != a->name; j++)
                ;
        }
        if (j == n) {
            b->assigns[n++] = *a;
            continue;
        }
        Assign *first = &b->assigns[j];
        if (first->span.file == a->span.file && strncmp(L->sources[a->span.file]->display, "<-D", 3) != 0)
            warn(L, a->span, "%s was assigned on line %u but was overwritten", a->name->name,
                 (unsigned)first->span.line);
        first->expr = a->expr;
        first->expr_span = a->span;
    }
    b->nassigns = n;
    return b;
}

Block *parse_file(Lang *L, uint32_t file)
{
    Source *s = L->sources[file];
    Parser p = {0};
    p.L = L;
    p.file = file;
    lex_init(&p.lx, s->text, s->len, file, &L->parse);
    advance(&p);
    RawBlock rb = {0};
    while (!check(&p, TOK_EOF) && !L->stop_parsing) {
        if (check(&p, TOK_RBRACE)) {
            error_at(&p, p.cur.span, "%s", "unmatched '}'");
            advance(&p);
            p.panic = false;
            continue;
        }
        statement(&p, &rb);
    }
    return finish_block(&p, &rb);
}

Expr *parse_expression(Lang *L, uint32_t file)
{
    Source *s = L->sources[file];
    Parser p = {0};
    p.L = L;
    p.file = file;
    lex_init(&p.lx, s->text, s->len, file, &L->parse);
    advance(&p);
    Expr *e = expr(&p);
    if (!check(&p, TOK_EOF))
        error_expected(&p, "end of the expression");
    return e;
}

