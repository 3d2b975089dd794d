/* parser.c - tokens -> syntax tree: a recursive-descent parser for OpenSCAD 2021.01.
 * Second stage of the pipeline.  Recovers from errors in panic mode (resynchronising at a
 * statement boundary), reports at most 20 errors, and sorts each scope's statements into a
 * Block for the evaluator.  `include <f>` is expanded here, in place.  Errors say what was
 * expected and what was found; an opener left unclosed gets a note, and a missing ';' before
 * a new line is reported without losing that line.  Nesting is bounded (MAX_NESTING), so no
 * input can exhaust the stack.
 *
 * Grammar (EBNF; terminals quoted):
 *   file        = { statement | "use" PATH } EOF
 *   statement   = ";" | "{" { statement } "}" | assignment | moddef | funcdef
 *               | "include" PATH | instantiation
 *   assignment  = name "=" expr ";"
 *   moddef      = "module" name "(" params ")" statement
 *   funcdef     = "function" name "(" params ")" "=" expr ";"
 *   params      = [ param { "," param } [ "," ] ]      param = name [ "=" expr ]
 *   instantiation = { "!" | "#" | "%" | "*" } ( ifstmt | call )
 *   ifstmt      = "if" "(" expr ")" child [ "else" child ]
 *   call        = modname "(" args ")" child
 *   modname     = name | "for" | "let" | "echo" | "assert" | "each"
 *   child       = ";" | "{" { statement } "}" | instantiation
 *   args        = [ arg { "," arg } ]   (no trailing ",")  arg = [ name "=" ] expr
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

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    MAX_ERRORS = 20,          /* syntax errors reported before the parser gives up */
    MAX_INCLUDE_DEPTH = 64,   /* include chains deeper than this stop with an error */
    MAX_NESTING = 2000,       /* expressions and statements nested deeper than this stop */
    BINARY_SCAN = 4096,       /* bytes looked at to tell a binary file from a script */
};

/* An assignment that a later one in its scope replaces. */
typedef struct Overwrite {
    Span at;            /* the later assignment */
    const Atom *name;
    uint32_t prev;      /* line of the assignment it replaces */
    uint32_t of;        /* its file + 1, where OpenSCAD names it; 0: the same, unnamed */
    uint32_t nkey, key[MAX_INCLUDE_DEPTH + 2];  /* its place in the text as pasted: the
                                                   offsets of the includes down to it */
} Overwrite;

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

/* A delimiter waiting for its closer, for the notes at an unclosed opener. */
typedef struct Open {
    TokKind closer;
    Span span;
    bool semis;               /* a list comprehension for's '(': ';' may come inside */
} Open;

typedef struct Parser {
    Lang *L;
    Lexer lx;
    Token cur, prev;
    bool panic;               /* an error was reported; quiet until resynchronised */
    uint32_t file;
    int include_depth;
    int nesting;
    int depth;                /* statements nested around the current one (0: the file's top
                                 level, and an included file's where it is included at it) */
    Open *open;               /* innermost last; an included file has its own */
    size_t nopen, capopen;
    Expr *primary;            /* parsed already: the next primary() returns it (body_element) */
    bool top_block;           /* finishing a file's top-level block (finish_block) */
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

/* Reports a syntax error unless one is being recovered from.  Returns whether it did. */
static bool error_at(Parser *p, Span sp, const char *fmt, const char *arg)
{
    if (p->panic || p->L->stop_parsing)
        return false;
    p->panic = true;
    diag_at(p->L, LANG_ERROR, sp, fmt, arg);
    if (p->L->nerrors >= MAX_ERRORS) {
        diag_at(p->L, LANG_NOTE, (Span){0}, "stopping after %d errors", MAX_ERRORS);
        p->L->stop_parsing = true;
    }
    return true;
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
    if (p->cur.kind == TOK_STRING && p->cur.bad.line)
        warn(p->L, p->cur.bad, "invalid UTF-8 in a string: byte 0x%02x is kept as it is",
             p->cur.bad_byte);
}

static bool check(const Parser *p, TokKind k) { return p->cur.kind == k; }

static bool match(Parser *p, TokKind k)
{
    if (!check(p, k))
        return false;
    advance(p);
    return true;
}

static const char *closer_name(TokKind closer)
{
    return lex_tok_name(closer == TOK_RPAREN ? TOK_LPAREN
                        : closer == TOK_RBRACKET ? TOK_LBRACKET : TOK_LBRACE);
}

/* Records an opener whose closer `closer` is expected later. */
static void open_push(Parser *p, TokKind closer, Span sp)
{
    Open o = {closer, sp, false};
    PUSH(p, p->open, p->nopen, p->capopen, o);
}

/* Forgets the opener at sp and everything opened after it. */
static void open_pop(Parser *p, Span sp)
{
    for (size_t i = p->nopen; i-- > 0;)
        if (p->open[i].span.off == sp.off) {
            p->nopen = i;
            return;
        }
}

static bool is_open(const Parser *p, TokKind closer)
{
    for (size_t i = 0; i < p->nopen; i++)
        if (p->open[i].closer == closer)
            return true;
    return false;
}

/* How a token is named in "found ..." */
static void describe(const Token *t, char *buf, size_t n)
{
    switch (t->kind) {
    case TOK_EOF:
        snprintf(buf, n, "the end of the file");
        break;
    case TOK_IDENT:
    case TOK_NUMBER:
        snprintf(buf, n, "'%.*s%s'", (int)(t->len > 40 ? 40 : t->len), t->text,
                 t->len > 40 ? "..." : "");
        break;
    case TOK_STRING:
        snprintf(buf, n, "a string");
        break;
    case TOK_INCLUDE:
    case TOK_USE:
        snprintf(buf, n, "'%s <%.*s>'", t->kind == TOK_INCLUDE ? "include" : "use",
                 (int)(t->len > 40 ? 40 : t->len), t->text);
        break;
    default:
        snprintf(buf, n, "%s", lex_tok_name(t->kind));
        break;
    }
}

/* The place just after the previous token: where a missing ';' or ')' belongs. */
static Span after_prev(const Parser *p)
{
    Span sp = p->prev.span;
    sp.col += sp.len;
    sp.off += sp.len;
    sp.len = 1;
    return sp;
}

/* Reports "expected WHAT, found X".  When X is the end of the file, or starts a later line
 * and the previous token ended no statement, the caret goes just after that token, where
 * WHAT was missed.  A closer that nothing opened is reported as unmatched instead.
 * Returns whether it reported (nothing is reported while recovering from an error). */
static bool report_expected(Parser *p, const char *what)
{
    const Token *t = &p->cur;
    char found[120], msg[400];
    if ((t->kind == TOK_RPAREN || t->kind == TOK_RBRACKET || t->kind == TOK_RBRACE) &&
        !is_open(p, t->kind)) {
        snprintf(msg, sizeof msg, "unmatched %s (nothing opened it)", lex_tok_name(t->kind));
        return error_at(p, t->span, "%s", msg);
    }
    describe(t, found, sizeof found);
    snprintf(msg, sizeof msg, "expected %s, found %s", what, found);
    TokKind pk = p->prev.kind;
    bool ended = pk == TOK_SEMI || pk == TOK_LBRACE || pk == TOK_RBRACE;  /* a statement */
    bool later = p->prev.span.line && p->prev.span.file == t->span.file &&
                 (t->kind == TOK_EOF || (t->span.line > p->prev.span.line && !ended));
    return error_at(p, later ? after_prev(p) : t->span, "%s", msg);
}

/* report_expected, and at the end of the file a note at the innermost unclosed opener. */
static void error_expected(Parser *p, const char *what)
{
    if (report_expected(p, what) && check(p, TOK_EOF) && p->nopen) {
        const Open *o = &p->open[p->nopen - 1];
        diag_at(p->L, LANG_NOTE, o->span, "this %s is never closed", closer_name(o->closer));
    }
}

static void expect(Parser *p, TokKind k, const char *what)
{
    if (!match(p, k))
        error_expected(p, what);
}

/* Expects the closer k of the delimiter opened at `open` (what: how to name what may come,
 * e.g. "',' or ')'"); a missing closer gets a note at its opener. */
static void expect_close(Parser *p, TokKind k, Span open, const char *what)
{
    if (!match(p, k)) {
        char buf[80];
        if (!what) {
            snprintf(buf, sizeof buf, "%s", lex_tok_name(k));
            what = buf;
        }
        if (report_expected(p, what) && !check(p, k))
            diag_at(p->L, LANG_NOTE, open, "to match this %s", closer_name(k));
        return;  /* still open: synchronize skips to its closer */
    }
    open_pop(p, open);
}

/* Expects the ';' that ends a statement.  When the next token starts a new line (or closes
 * the block), parsing goes on as if the ';' were there: the next line is not lost.  Stray
 * closers in its place are one error and are stepped over. */
static void expect_semi(Parser *p, const char *what)
{
    if (match(p, TOK_SEMI))
        return;
    bool was = p->panic;
    TokKind k = p->cur.kind;
    if ((k == TOK_RPAREN || k == TOK_RBRACKET || k == TOK_RBRACE) && !is_open(p, k)) {
        /* a stray closer: reported and stepped over; with a ';' after it, that is all */
        report_expected(p, what);
        while ((check(p, TOK_RPAREN) || check(p, TOK_RBRACKET) || check(p, TOK_RBRACE)) &&
               !is_open(p, p->cur.kind))
            advance(p);
        if (match(p, TOK_SEMI) && !was)
            p->panic = false;
        return;
    }
    error_expected(p, what);
    if (!was && p->panic && !p->L->stop_parsing &&
        (check(p, TOK_EOF) || check(p, TOK_RBRACE) || p->cur.span.line > p->prev.span.line))
        p->panic = false;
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

/* Counts one level of nesting; past MAX_NESTING the parse stops with one error. */
static void enter(Parser *p)
{
    if (++p->nesting > MAX_NESTING && !p->L->stop_parsing) {
        char msg[120];
        snprintf(msg, sizeof msg, "nested more than %d levels deep (brackets, parentheses, "
                 "blocks or operators)", MAX_NESTING);
        error_at(p, p->cur.span, "%s", msg);  /* quiet if an error is being recovered */
        p->L->stop_parsing = true;
    }
}

/* ---- expressions ------------------------------------------------------------------------- */

static Expr *expr(Parser *p);
static Expr *element(Parser *p);
static Expr *body_element(Parser *p);

/* Skips a run of commas; true if there was one.  OpenSCAD's lists take empty slots: several
 * commas between items count as one, and so do commas before the first item of arguments
 * and parameters. */
static bool commas(Parser *p)
{
    bool any = false;
    while (match(p, TOK_COMMA))
        any = true;
    return any;
}

/* args = [ { "," } arg { "," { "," } arg } ] ; the caller has consumed "(" and expects ")"
 * after. */
static ArgList args(Parser *p, bool allow_semi_end)
{
    ArgList l = {0};
    size_t cap = 0;
    if (!commas(p) && (check(p, TOK_RPAREN) || (allow_semi_end && check(p, TOK_SEMI))))
        return l;
    for (;;) {
        Arg a = {0};
        a.span = p->cur.span;
        if (check(p, TOK_IDENT)) {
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
        if (!commas(p) || p->L->stop_parsing)
            break;
        if (check(p, TOK_RPAREN)) {  /* OpenSCAD takes no trailing ',' in arguments */
            error_expected(p, "an argument after ','");
            break;
        }
    }
    return l;
}

/* params = { "," } [ param { "," { "," } param } { "," } ] ; then the caller expects ")",
 * and *what is how to name what else could have come. */
/* Can evaluating x neither warn nor echo, nor fail?  Literals and vectors of them. */
static bool silent_expr(const Expr *x)
{
    switch (x->kind) {
    case EX_NUM: case EX_STR: case EX_BOOL: case EX_UNDEF: return true;
    case EX_VEC:
        if (x->u.vec.has_lc)
            return false;
        for (size_t i = 0; i < x->u.vec.count; i++)
            if (!silent_expr(x->u.vec.items[i]))
                return false;
        return true;
    default: return false;
    }
}

/* A literal as OpenSCAD counts one: a number, string, boolean or undef, a vector or range of
 * literals, or '-', '+' or '!' of one. */
static bool literal_expr(const Expr *x)
{
    switch (x->kind) {
    case EX_UNARY: return literal_expr(x->u.op.a);
    case EX_RANGE:
        return literal_expr(x->u.range.begin) && literal_expr(x->u.range.end) &&
               (!x->u.range.step || literal_expr(x->u.range.step));
    default: return silent_expr(x);
    }
}

static ParamList params(Parser *p, const char **what)
{
    *what = "a parameter name or ')'";
    ParamList l = {0};
    size_t cap = 0;
    commas(p);
    while (check(p, TOK_IDENT)) {
        Param q = {0};
        q.span = p->cur.span;
        q.name = intern_tok(p, &p->cur);
        advance(p);
        if (match(p, TOK_ASSIGN)) {
            q.def = expr(p);
            q.silent = silent_expr(q.def);
        }
        PUSH(p, l.items, l.count, cap, q);
        if (!commas(p)) {
            *what = "',' or ')'";
            return l;
        }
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

/* "(" args ")" after let/assert/echo; after names the keyword for messages. */
static ArgList paren_args(Parser *p, const char *after)
{
    Span open = p->cur.span;
    char what[40];
    snprintf(what, sizeof what, "'(' after '%s'", after);
    if (!match(p, TOK_LPAREN)) {
        error_expected(p, what);
        return (ArgList){0};
    }
    open_push(p, TOK_RPAREN, open);
    ArgList a = args(p, false);
    expect_close(p, TOK_RPAREN, open, "',' or ')'");
    return a;
}

/* The rest of a vector or range literal after "[". */
static Expr *vector(Parser *p)
{
    Span open = p->prev.span;
    Expr *e = new_expr(p, EX_VEC, open);
    if (check(p, TOK_COMMA)) {  /* [,] and [,,] are empty; [,1] is an error, as in OpenSCAD */
        Lexer save = p->lx;
        Token t = p->cur, pv = p->prev;
        commas(p);
        if (!check(p, TOK_RBRACKET)) {
            p->lx = save;
            p->cur = t;
            p->prev = pv;
        }
    }
    if (match(p, TOK_RBRACKET)) {
        e->span = span_to(open, p->prev.span);
        return e;
    }
    open_push(p, TOK_RBRACKET, open);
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
        expect_close(p, TOK_RBRACKET, open, "']' after the range");
        r->span = span_to(open, p->prev.span);
        return r;
    }
    size_t cap = 0;
    PUSH(p, e->u.vec.items, e->u.vec.count, cap, first);
    while (commas(p) && !check(p, TOK_RBRACKET) && !p->L->stop_parsing) {
        Expr *x = body_element(p);
        PUSH(p, e->u.vec.items, e->u.vec.count, cap, x);
    }
    for (size_t i = 0; i < e->u.vec.count; i++)
        if (e->u.vec.items[i]->kind >= EX_LC_FOR)
            e->u.vec.has_lc = true;
    expect_close(p, TOK_RBRACKET, open, "',' or ']'");
    e->span = span_to(open, p->prev.span);
    return e;
}

/* "(" after for/if in a list comprehension; false (and an error) if it is missing. */
static bool lc_open(Parser *p, const char *after, Span *open)
{
    *open = p->cur.span;
    if (match(p, TOK_LPAREN)) {
        open_push(p, TOK_RPAREN, *open);
        p->open[p->nopen - 1].semis = strcmp(after, "for") == 0;
        return true;
    }
    char what[40];
    snprintf(what, sizeof what, "'(' after '%s'", after);
    error_expected(p, what);
    return false;
}

static Expr *lc_for(Parser *p, Span sp)
{
    Span open;
    if (!lc_open(p, "for", &open))
        return new_expr(p, EX_UNDEF, sp);
    Expr *e;
    ArgList init = args(p, true);
    if (match(p, TOK_SEMI)) {
        e = new_expr(p, EX_LC_CFOR, sp);
        e->u.cfor.init = init;
        e->u.cfor.cond = expr(p);
        expect(p, TOK_SEMI, "';' after the condition of a C-style for");
        e->u.cfor.update = args(p, false);
    } else {
        e = new_expr(p, EX_LC_FOR, sp);
        e->u.let.args = init;
    }
    expect_close(p, TOK_RPAREN, open, e->kind == EX_LC_CFOR ? "',' or ')'" : "',', ';' or ')'");
    Expr *body = body_element(p);
    if (e->kind == EX_LC_CFOR)
        e->u.cfor.body = body;
    else
        e->u.let.body = body;
    return e;
}

/* element: a list-comprehension clause or an expression */
static Expr *element(Parser *p)
{
    Span sp = p->cur.span;
    if (!check(p, TOK_FOR) && !check(p, TOK_IF) && !check(p, TOK_LET) && !check(p, TOK_EACH))
        return expr(p);
    enter(p);
    Expr *e;
    if (match(p, TOK_FOR)) {
        e = lc_for(p, sp);
    } else if (match(p, TOK_IF)) {
        e = new_expr(p, EX_LC_IF, sp);
        Span open;
        if (lc_open(p, "if", &open)) {
            e->u.tern.cond = expr(p);
            expect_close(p, TOK_RPAREN, open, NULL);
        } else {
            e->u.tern.cond = new_expr(p, EX_UNDEF, sp);
        }
        e->u.tern.then = body_element(p);
        if (match(p, TOK_ELSE))
            e->u.tern.els = body_element(p);
    } else if (match(p, TOK_LET)) {
        e = new_expr(p, EX_LC_LET, sp);
        e->u.let.args = paren_args(p, "let");
        e->u.let.body = body_element(p);
    } else {
        advance(p);  /* each */
        e = new_expr(p, EX_LC_EACH, sp);
        e->u.op.a = body_element(p);
    }
    p->nesting--;
    return e;
}

/* The kind of the token after the current one (a lexing error is skipped: advance reports
 * it when it gets there). */
static TokKind peek_kind(const Parser *p)
{
    Lexer copy = p->lx;
    Token t;
    do
        t = lex_next(&copy);
    while (t.kind == TOK_ERROR);
    return t.kind;
}

static bool lc_keyword(TokKind k)
{
    return k == TOK_FOR || k == TOK_IF || k == TOK_LET || k == TOK_EACH;
}

/* An element where OpenSCAD also takes a comprehension in one pair of parentheses: a vector
 * element after the first, and the body of for, if, else, let and each (`[for (i = v)
 * (each [i, i])]`).  `(let (...) x)` stays an expression, which operators may follow; it is
 * a comprehension when its body is one. */
static Expr *body_element(Parser *p)
{
    if (!check(p, TOK_LPAREN))
        return element(p);
    TokKind k = peek_kind(p);
    if (!lc_keyword(k))
        return element(p);
    Span open = p->cur.span;
    advance(p);
    open_push(p, TOK_RPAREN, open);
    Expr *e;
    if (k == TOK_LET) {
        Span sp = p->cur.span;
        advance(p);
        enter(p);
        ArgList args = paren_args(p, "let");
        bool lc = lc_keyword(p->cur.kind) && !check(p, TOK_LET);
        lc = lc || (check(p, TOK_LPAREN) && lc_keyword(peek_kind(p)));
        e = new_expr(p, lc ? EX_LC_LET : EX_LET, sp);
        e->u.let.args = args;
        e->u.let.body = lc ? body_element(p) : expr(p);
        e->span = span_to(sp, p->prev.span);
        p->nesting--;
        expect_close(p, TOK_RPAREN, open, NULL);
        if (lc)
            return e;
        p->primary = e;  /* a parenthesised expression: operators may follow */
        return expr(p);
    }
    e = element(p);
    expect_close(p, TOK_RPAREN, open, NULL);
    return e;
}

static Expr *primary(Parser *p)
{
    Token t = p->cur;
    Expr *e;
    if (p->primary) {
        e = p->primary;
        p->primary = NULL;
        return e;
    }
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
        open_push(p, TOK_RPAREN, t.span);
        e = expr(p);
        expect_close(p, TOK_RPAREN, t.span, NULL);
        return e;
    case TOK_LBRACKET:
        advance(p);
        return vector(p);
    case TOK_LET:
    case TOK_ASSERT:
    case TOK_ECHO:
    case TOK_FUNCTION: {
        /* OpenSCAD's grammar puts these below every operator: `1 + let (...) x` is wrong */
        char what[120];
        snprintf(what, sizeof what, "an expression (put %s (...) ... in parentheses to use "
                 "it inside an operation)", lex_tok_name(t.kind));
        error_expected(p, what);
        return new_expr(p, EX_UNDEF, t.span);
    }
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
            open_push(p, TOK_RPAREN, sp);
            Expr *c = new_expr(p, EX_CALL, e->span);
            c->u.call.callee = e;
            if (e->kind == EX_VAR)
                c->u.call.name = e->u.var;
            c->u.call.args = args(p, false);
            expect_close(p, TOK_RPAREN, sp, "',' or ')'");
            c->span = span_to(e->span, p->prev.span);
            e = c;
        } else if (match(p, TOK_LBRACKET)) {
            open_push(p, TOK_RBRACKET, sp);
            Expr *x = new_expr(p, EX_INDEX, e->span);
            x->u.index.obj = e;
            x->u.index.idx = expr(p);
            expect_close(p, TOK_RBRACKET, sp, NULL);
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
    if (match(p, TOK_CARET)) {
        enter(p);
        e = binary(p, TOK_CARET, e, unary(p), EX_BINARY);
        p->nesting--;
    }
    return e;
}

static Expr *unary(Parser *p)
{
    Token t = p->cur;
    if (!p->primary && (match(p, TOK_MINUS) || match(p, TOK_PLUS) || match(p, TOK_BANG))) {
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
    Span sp = p->primary ? p->primary->span : p->cur.span;
    enter(p);
    Expr *e;
    /* a pending primary (body_element) starts an expression of operators: the last branch */
    if (!p->primary && match(p, TOK_FUNCTION)) {
        e = new_expr(p, EX_FUNC, sp);
        Span open = p->cur.span;
        if (match(p, TOK_LPAREN)) {
            open_push(p, TOK_RPAREN, open);
            const char *what;
            e->u.func.params = params(p, &what);
            expect_close(p, TOK_RPAREN, open, what);
        } else {
            error_expected(p, "'(' after 'function'");
        }
        e->u.func.body = expr(p);
    } else if (!p->primary &&
               (match(p, TOK_LET) || match(p, TOK_ASSERT) || match(p, TOK_ECHO))) {
        TokKind k = p->prev.kind;
        e = new_expr(p, k == TOK_LET ? EX_LET : k == TOK_ASSERT ? EX_ASSERT : EX_ECHO, sp);
        e->u.let.args = paren_args(p, k == TOK_LET ? "let" : k == TOK_ASSERT ? "assert" : "echo");
        if (k == TOK_LET || starts_expr(p->cur.kind))
            e->u.let.body = expr(p);
    } else {
        e = level(p, 0);
        if (match(p, TOK_QUESTION)) {
            Expr *t = new_expr(p, EX_TERNARY, e->span);
            t->u.tern.cond = e;
            t->u.tern.then = expr(p);
            expect(p, TOK_COLON, "':' of the conditional 'a ? b : c'");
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

/* Skips to a statement boundary after an error: past a ';' or before a '}' at this depth,
 * or before 'module'/'function'.  The delimiters the statement left open (open[base..])
 * are still to be closed by the tokens skipped; a ';' inside one of a C-style for's '('
 * is no boundary.  A '}' that nothing opened is part of the error: skipped. */
static void synchronize(Parser *p, size_t base)
{
    int depth = 0;  /* delimiters opened while skipping */
    size_t inside = p->nopen;
    p->panic = false;
    while (!check(p, TOK_EOF)) {
        TokKind k = p->cur.kind;
        if (k == TOK_SEMI && depth == 0) {
            advance(p);
            if (inside > base && p->open[inside - 1].semis)
                continue;
            return;
        }
        if (k == TOK_RBRACE) {
            if (depth == 0 && is_open(p, TOK_RBRACE))
                return;
            if (depth > 0)
                depth--;
            advance(p);
            if (depth == 0 && is_open(p, TOK_RBRACE))
                return;
            continue;
        }
        if (k == TOK_LBRACE || k == TOK_LPAREN || k == TOK_LBRACKET)
            depth++;
        else if ((k == TOK_RPAREN || k == TOK_RBRACKET) && depth > 0)
            depth--;
        else if ((k == TOK_RPAREN || k == TOK_RBRACKET) && inside > base)
            inside--;
        if (depth == 0 && (k == TOK_MODULE || k == TOK_FUNCTION))
            return;
        advance(p);
    }
}

/* "{" { statement } "}" ; the caller saw "{". Statements go into rb. */
static void brace_body(Parser *p, RawBlock *rb, Span open)
{
    open_push(p, TOK_RBRACE, open);
    while (!check(p, TOK_RBRACE) && !check(p, TOK_EOF) && !p->L->stop_parsing)
        statement(p, rb);
    expect_close(p, TOK_RBRACE, open, NULL);
}

static bool is_modname(TokKind k)
{
    return k == TOK_IDENT || k == TOK_FOR || k == TOK_LET || k == TOK_ECHO ||
           k == TOK_ASSERT || k == TOK_EACH;
}

/* Whether k can start the child of a module call or of an if: a statement that is an
 * instantiation, ';' or a block. */
static bool starts_child(TokKind k)
{
    return is_modname(k) || k == TOK_SEMI || k == TOK_LBRACE || k == TOK_IF ||
           k == TOK_BANG || k == TOK_HASH || k == TOK_PERCENT || k == TOK_STAR;
}

/* child = ";" | "{" { statement } "}" | instantiation ; returns NULL for ";".
 * what names the missing piece for the error, e.g. "';' after 'cube(...)'". */
static Block *child(Parser *p, bool *empty, const char *what)
{
    RawBlock rb = {0};
    *empty = false;
    if (match(p, TOK_SEMI)) {
        *empty = true;
        return NULL;
    }
    if (!starts_child(p->cur.kind)) {
        error_expected(p, what);
        *empty = true;
        return NULL;
    }
    if (check(p, TOK_IDENT) && peek_kind(p) == TOK_ASSIGN) {  /* as OpenSCAD: a syntax error */
        char msg[200];
        snprintf(msg, sizeof msg, "expected %s, found an assignment to '%.*s' (an assignment "
                 "goes in braces: { %.*s = ...; })", what, (int)p->cur.len, p->cur.text,
                 (int)p->cur.len, p->cur.text);
        error_at(p, p->cur.span, "%s", msg);
        *empty = true;
        return NULL;
    }
    if (match(p, TOK_LBRACE))
        brace_body(p, &rb, p->prev.span);
    else
        statement(p, &rb);
    return finish_block(p, &rb);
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
        if (!match(p, TOK_LPAREN)) {
            error_expected(p, "'(' after 'if'");
            return;
        }
        open_push(p, TOK_RPAREN, open);
        in->cond = expr(p);
        expect_close(p, TOK_RPAREN, open, NULL);
        if (p->panic)
            return;
        in->children = child(p, &empty, "a statement after 'if (...)'");
        if (match(p, TOK_ELSE))
            in->els = child(p, &empty, "a statement after 'else'");
    } else if (is_modname(p->cur.kind)) {
        in->kind = INST_CALL;
        in->name = intern_tok(p, &p->cur);
        advance(p);
        Span open = p->cur.span;
        if (!match(p, TOK_LPAREN)) {
            char what[200];
            if (p->prev.kind == TOK_IDENT && !mods)
                snprintf(what, sizeof what, "'=' or '(' after '%s'", in->name->name);
            else
                snprintf(what, sizeof what, "'(' after '%s'", in->name->name);
            error_expected(p, what);
            return;
        }
        open_push(p, TOK_RPAREN, open);
        in->args = args(p, false);
        expect_close(p, TOK_RPAREN, open, "',' or ')'");
        if (p->panic)
            return;
        char what[200];
        snprintf(what, sizeof what, "';' after '%.100s(...)'", in->name->name);
        in->children = child(p, &empty, what);
    } else if (check(p, TOK_ELSE)) {
        error_at(p, p->cur.span, "%s", "'else' without an 'if' before it");
        return;
    } else {
        error_expected(p, mods ? "a module call after the modifier" : "a statement");
        return;
    }
    PUSH(p, rb->insts, rb->ninsts, rb->capinsts, in);
}

/* The canonical path of a file, in buf; false if it cannot be resolved. */
static bool canonical(const char *path, char *buf)
{
    return strcmp(path, "<stdin>") != 0 && realpath(path, buf) != NULL;
}

/* Whether path is the file being parsed or one that includes it. */
static bool includes_itself(Parser *p, const char *path, bool *direct)
{
    char want[PATH_MAX], have[PATH_MAX];
    if (!canonical(path, want))
        return false;
    uint32_t f = p->file;
    for (int n = 0; n <= MAX_INCLUDE_DEPTH && f < p->L->nsources; n++) {
        const Source *s = p->L->sources[f];
        if (canonical(s->path, have) && strcmp(have, want) == 0) {
            *direct = n == 0;
            return true;
        }
        if (!s->included_from)
            break;
        f = s->included_from - 1;
    }
    return false;
}

static void parse_statements(Parser *p, RawBlock *rb);

static void include_file(Parser *p, RawBlock *rb, const Token *t)
{
    Lang *L = p->L;
    char *path = source_find(L, p->file, t->text);
    bool direct = false;
    if (path && includes_itself(p, path, &direct)) {
        error_at(p, t->span, direct ? "'%s' includes itself" :
                 "'%s' is already being included (an include cycle)", t->text);
        return;
    }
    if (path && p->include_depth >= MAX_INCLUDE_DEPTH) {
        char msg[120];
        snprintf(msg, sizeof msg, "includes nested more than %d files deep",
                 MAX_INCLUDE_DEPTH);
        error_at(p, t->span, "%s", msg);
        return;
    }
    size_t len;
    const char *err = NULL;
    char *text = path ? source_read(L, path, &len, &err) : NULL;
    if (!text) {
        L->unplaced = true;  /* OpenSCAD's log names no place for it */
        warn(L, t->span, "Can't open include file '%s'.", t->text);
        return;
    }
    uint32_t f = source_add(L, path, path, text, len);
    L->sources[f]->included_from = p->file + 1;
    L->sources[f]->included_at = t->span;
    Parser sub = {0};
    sub.L = L;
    sub.file = f;
    sub.include_depth = p->include_depth + 1;
    sub.nesting = p->nesting;
    sub.depth = p->depth - 1;  /* the include statement itself is no block */
    lex_init(&sub.lx, text, len, f, &L->parse);
    parse_statements(&sub, rb);
}

static void funcdef(Parser *p, RawBlock *rb)
{
    FuncDef *f = palloc(p, sizeof *f);
    f->span = p->cur.span;
    if (!check(p, TOK_IDENT)) {
        error_expected(p, "a function name after 'function'");
        return;
    }
    f->name = intern_tok(p, &p->cur);
    advance(p);
    Span open = p->cur.span;
    if (!match(p, TOK_LPAREN)) {
        error_expected(p, "'(' after the function name");
        return;
    }
    open_push(p, TOK_RPAREN, open);
    const char *what;
    f->params = params(p, &what);
    expect_close(p, TOK_RPAREN, open, what);
    expect(p, TOK_ASSIGN, "'=' after the parameters of a function");
    f->body = expr(p);
    expect_semi(p, "';' after the function definition");
    PUSH(p, rb->funcs, rb->nfuncs, rb->capfuncs, f);
}

static void moddef(Parser *p, RawBlock *rb)
{
    ModDef *m = palloc(p, sizeof *m);
    m->span = p->cur.span;
    if (!check(p, TOK_IDENT)) {  /* a call may name echo, for, ... a definition may not */
        error_expected(p, "a module name after 'module'");
        return;
    }
    m->name = intern_tok(p, &p->cur);
    advance(p);
    Span open = p->cur.span;
    if (!match(p, TOK_LPAREN)) {
        error_expected(p, "'(' after the module name");
        return;
    }
    open_push(p, TOK_RPAREN, open);
    const char *what;
    m->params = params(p, &what);
    expect_close(p, TOK_RPAREN, open, what);
    if (p->panic)
        return;
    RawBlock body = {0};
    if (match(p, TOK_LBRACE))
        brace_body(p, &body, p->prev.span);
    else
        statement(p, &body);
    m->body = finish_block(p, &body);
    for (size_t i = 0; m->body && i < m->body->nassigns; i++) {
        const Assign *a = &m->body->assigns[i];
        bool param = false;
        for (size_t k = 0; k < m->params.count && !param; k++)
            param = m->params.items[k].name == a->name;
        if (!param || !literal_expr(a->expr))
            continue;
        if (!m->literal_params)
            m->literal_params = palloc(p, m->body->nassigns * sizeof *m->literal_params);
        m->literal_params[m->nliteral_params++] = a->name;
    }
    PUSH(p, rb->mods, rb->nmods, rb->capmods, m);
}

/* name "=" expr ";" ; the name is consumed, cur is "=". */
static void assignment(Parser *p, RawBlock *rb, const Token *name)
{
    advance(p);
    Assign a = {0};
    a.name = intern_tok(p, name);
    a.span = name->span;
    a.expr = expr(p);
    a.expr_span = name->span;
    expect_semi(p, "';' after the assignment");
    PUSH(p, rb->assigns, rb->nassigns, rb->capassigns, a);
}

static void statement(Parser *p, RawBlock *rb)
{
    Token t = p->cur;
    size_t nopen = p->nopen;
    enter(p);
    p->depth++;
    switch (t.kind) {
    case TOK_SEMI:
        advance(p);
        break;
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
        if (p->depth > 1) {  /* as OpenSCAD: a syntax error */
            error_at(p, t.span, "%s", "'use' goes at the top level of a file, not inside a "
                     "block or a module");
            break;
        }
        UseRef u = {0};
        u.span = t.span;
        u.path = source_find(p->L, p->file, t.text);
        if (!u.path) {
            p->L->unplaced = true;  /* OpenSCAD's log names no place for it */
            warn(p->L, t.span, "Can't open library '%s'.", t.text);
        } else {
            PUSH(p, rb->uses, rb->nuses, rb->capuses, u);
        }
        break;
    }
    case TOK_IDENT: {
        /* name "=" : an assignment; otherwise an instantiation */
        Lexer save = p->lx;
        Token pv = p->prev;
        advance(p);
        if (check(p, TOK_ASSIGN)) {
            assignment(p, rb, &t);
            break;
        }
        bool inc = t.len == 7 && !memcmp(t.text, "include", 7);
        if ((inc || (t.len == 3 && !memcmp(t.text, "use", 3))) && !check(p, TOK_LPAREN)) {
            error_expected(p, inc ? "'<file>' after 'include'" : "'<file>' after 'use'");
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
    p->nesting--;
    p->depth--;
    /* after an error, a statement that still reached its own ';' needs no skipping, unless
       that ';' may have been one inside a C-style for */
    bool in_for = false;
    for (size_t i = nopen; i < p->nopen; i++)
        in_for |= p->open[i].semis;
    if (p->panic && p->prev.kind == TOK_SEMI && p->prev.span.off >= t.span.off &&
        p->prev.span.file == t.span.file && !in_for)
        p->panic = false;
    if (p->panic)
        synchronize(p, nopen);
    p->nopen = nopen;
}

/* Whether text looks like binary data rather than a script: many NUL or control bytes, or
 * bytes that are not UTF-8, near its start.  *at receives the offset of the first one. */
static bool looks_binary(const char *text, size_t len, size_t *at)
{
    size_t n = len < BINARY_SCAN ? len : BINARY_SCAN, bad = 0;
    *at = 0;
    for (size_t i = 0; i < n;) {
        unsigned char c = (unsigned char)text[i];
        unsigned long cp;
        size_t k = c < 0x80 ? 1 : lex_utf8_len(text + i, text + len, &cp);
        bool ok = k > 0 && (c >= 0x20 || c == '\t' || c == '\n' || c == '\r' || c == '\f' ||
                            c == '\v');
        if (!ok && bad++ == 0)
            *at = i;
        i += k ? k : 1;
    }
    return bad >= 8 && bad * 10 >= n;
}

/* Parses the statements of the parser's file up to its end into rb.  A binary file gets
 * one error instead of a screenful; a '}' that nothing opened is reported once. */
static void parse_statements(Parser *p, RawBlock *rb)
{
    Lang *L = p->L;
    const Source *s = L->sources[p->file];
    size_t at;
    if (looks_binary(s->text, s->len, &at)) {
        Span sp = {p->file, 1, 1, 0, 1};
        for (size_t i = 0; i < at; i++) {
            sp.col++;
            if (s->text[i] == '\n') {
                sp.line++;
                sp.col = 1;
            }
        }
        sp.off = (uint32_t)at;
        char msg[200];
        snprintf(msg, sizeof msg, "this is not a script: it holds binary data (byte 0x%02x)",
                 (unsigned char)s->text[at]);
        error_at(p, sp, "%s", msg);
        return;
    }
    advance(p);
    while (!check(p, TOK_EOF) && !L->stop_parsing) {
        if (check(p, TOK_RBRACE)) {
            error_at(p, p->cur.span, "%s", "unmatched '}' (nothing opened it)");
            while (check(p, TOK_RBRACE))
                advance(p);
            p->panic = false;
            continue;
        }
        statement(p, rb);
    }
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
        /* OpenSCAD's rule, from its logs: an assignment in the main script warns when it
         * replaces one there; one elsewhere, at a file's top level, when it replaces one of
         * the main script's or of its own file, naming that file; else nothing */
        uint32_t prev = first->expr_span.file, cur = a->span.file, main = L->main_file;
        bool warn_it = cur == main ? prev == main
                                   : p->top_block && (prev == main || prev == cur);
        if (warn_it && strncmp(L->sources[cur]->display, "<-D", 3) != 0) {
            Overwrite ow = {a->span, a->name, first->expr_span.line, cur == main ? 0 : prev + 1,
                            0, {0}};
            uint32_t back[MAX_INCLUDE_DEPTH + 2], nb = 0;
            back[nb++] = a->span.off;
            for (const Source *s = L->sources[cur];
                 s->included_from && nb < MAX_INCLUDE_DEPTH + 2;
                 s = L->sources[s->included_from - 1])
                back[nb++] = s->included_at.off;
            for (uint32_t k = 0; k < nb; k++)
                ow.key[k] = back[nb - 1 - k];
            ow.nkey = nb;
            PUSH(p, L->overwrites, L->noverwrites, L->capoverwrites, ow);
        }
        first->expr = a->expr;
        first->expr_span = a->span;
    }
    b->nassigns = n;
    return b;
}

static int by_place(const void *x, const void *y)
{
    const Overwrite *a = x, *b = y;
    for (uint32_t k = 0; k < a->nkey && k < b->nkey; k++)
        if (a->key[k] != b->key[k])
            return a->key[k] < b->key[k] ? -1 : 1;
    return a->nkey < b->nkey ? -1 : a->nkey > b->nkey;
}

/* OpenSCAD reports overwritten assignments in the order of the text as included files
 * paste it, each naming the line of the assignment it replaces; scopes finish inside out,
 * so they are sorted here. */
static void report_overwrites(Lang *L)
{
    if (L->noverwrites == 0)
        return;  /* (qsort may not be given the NULL of an empty list) */
    qsort(L->overwrites, L->noverwrites, sizeof *L->overwrites, by_place);
    for (size_t i = 0; i < L->noverwrites; i++) {
        const Overwrite *o = &L->overwrites[i];
        if (o->of)
            warn(L, o->at, "%s was assigned on line %u of \"%s\" but was overwritten",
                 o->name->name, (unsigned)o->prev, source_from_main(L, o->of - 1));
        else
            warn(L, o->at, "%s was assigned on line %u but was overwritten", o->name->name,
                 (unsigned)o->prev);
    }
    L->noverwrites = 0;
}

Block *parse_file(Lang *L, uint32_t file)
{
    Parser p = {0};
    p.L = L;
    p.file = file;
    Source *s = L->sources[file];
    lex_init(&p.lx, s->text, s->len, file, &L->parse);
    RawBlock rb = {0};
    parse_statements(&p, &rb);
    p.top_block = true;
    Block *b = finish_block(&p, &rb);
    report_overwrites(L);
    return b;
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
        error_expected(&p, "the end of the -D value");
    return e;
}
