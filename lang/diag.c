/* diag.c - diagnostics: every message of the language goes through here to the caller's
 * callback, with its file, line, column, source line and caret span.  Notes follow for the
 * include chain of the place and, for runtime errors, the call trace. */
#include "interp.h"

#include <stdio.h>
#include <string.h>

const char *diag_file(const Lang *L, Span sp)
{
    return sp.file < L->nsources ? L->sources[sp.file]->display : "?";
}

static void emit(Lang *L, LangLevel lv, Span sp, const char *text)
{
    LangMessage m = {0};
    m.level = lv;
    m.text = text;
    m.log_unplaced = L->unplaced;
    if (sp.line && sp.file < L->nsources) {
        const Source *s = L->sources[sp.file];
        m.path = s->display;
        m.line = (int)sp.line;
        m.col = (int)sp.col;
        m.span = sp.len ? (int)sp.len : 1;
        if (sp.line <= s->nlines) {
            size_t a = s->lines[sp.line - 1];
            size_t b = a;
            while (b < s->len && s->text[b] != '\n' && s->text[b] != '\r')
                b++;
            m.src_line = s->text + a;
            m.src_len = (int)(b - a);
            if (m.col - 1 + m.span > m.src_len + 1)
                m.span = m.src_len + 1 - (m.col - 1) > 0 ? m.src_len + 1 - (m.col - 1) : 1;
        }
    }
    if (L->opt->on_message)
        L->opt->on_message(L->opt->ctx, &m);
}

enum { CHAIN_INNER = 4, CHAIN_OUTER = 4, CHAIN_MAX = 256, TRACE_INNER = 8, TRACE_OUTER = 4 };

/* Notes for the include/use chain of file, innermost first; a long chain shows its
 * innermost and outermost links around a count of the rest. */
static void include_chain(Lang *L, uint32_t f)
{
    const Source *links[CHAIN_MAX];
    size_t n = 0;
    while (f < L->nsources && L->sources[f]->included_from && n < CHAIN_MAX) {
        links[n++] = L->sources[f];
        f = L->sources[f]->included_from - 1;
    }
    for (size_t i = 0; i < n; i++) {
        if (n > CHAIN_INNER + CHAIN_OUTER + 1 && i >= CHAIN_INNER && i < n - CHAIN_OUTER) {
            if (i == CHAIN_INNER) {
                char text[80];
                snprintf(text, sizeof text, "... %zu more levels of include ...",
                         n - CHAIN_INNER - CHAIN_OUTER);
                emit(L, LANG_NOTE, (Span){0}, text);
            }
            continue;
        }
        emit(L, LANG_NOTE, links[i]->included_at,
             links[i]->used ? "used from here" : "included from here");
    }
}

enum { WARNING_REPEATS = 5 };  /* OpenSCAD shows an identical warning at most 5 times in a row */

/* A key for a message's text and place (file and line, as OpenSCAD compares them). */
static uint64_t message_key(const char *text, Span sp)
{
    uint64_t h = 1469598103934665603ull;
    for (const char *c = text; *c; c++)
        h = (h ^ (unsigned char)*c) * 1099511628211ull;
    return (h ^ ((uint64_t)sp.file << 40) ^ sp.line) * 1099511628211ull;
}

/* True if OpenSCAD would not show this message: a warning repeated more than 5 times in a
 * row (other warnings break the run, echoes do not), or a DEPRECATED note already given. */
static bool repeated(Lang *L, LangLevel lv, Span sp, const char *text)
{
    uint64_t k = message_key(text, sp);
    if (lv == LANG_WARNING) {
        L->last_warning_runs = k == L->last_warning ? L->last_warning_runs + 1 : 1;
        L->last_warning = k;
        return L->last_warning_runs > WARNING_REPEATS;
    }
    for (size_t i = 0; i < L->ndeprecated; i++)
        if (L->deprecated[i] == k)
            return true;
    if (L->ndeprecated == L->capdeprecated) {
        size_t ncap = L->capdeprecated ? L->capdeprecated * 2 : 16;
        uint64_t *n = csg_arena_alloc(&L->parse, ncap * sizeof *n);
        if (!n)
            return false;
        if (L->ndeprecated)
            memcpy(n, L->deprecated, L->ndeprecated * sizeof *n);
        L->deprecated = n;
        L->capdeprecated = ncap;
    }
    L->deprecated[L->ndeprecated++] = k;
    return false;
}

void diag_vat(Lang *L, LangLevel lv, Span sp, const char *fmt, va_list ap)
{
    char text[1024];
    if (vsnprintf(text, sizeof text, fmt, ap) >= (int)sizeof text)
        memcpy(text + sizeof text - 4, "...", 4);  /* a 100,000-character name, say */
    bool strict_stop = false;
    if ((lv == LANG_WARNING && !L->opt->strict) || lv == LANG_DEPRECATED) {
        if (repeated(L, lv, sp, text)) {
            L->unplaced = false;
            return;
        }
    }
    if (lv == LANG_WARNING && L->opt->strict) {
        lv = LANG_ERROR;
        strict_stop = L->evaluating;
    }
    if (lv == LANG_ERROR)
        L->nerrors++;
    else if (lv == LANG_WARNING)
        L->nwarnings++;
    emit(L, lv, sp, text);
    L->unplaced = false;
    if (lv != LANG_NOTE && lv != LANG_TRACE && lv != LANG_ECHO && sp.line)
        include_chain(L, sp.file);
    if (strict_stop) {
        emit(L, LANG_NOTE, (Span){0}, "this is a warning; --strict makes it an error");
        longjmp(*L->bail, 1);
    }
}

void diag_at(Lang *L, LangLevel lv, Span sp, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_vat(L, lv, sp, fmt, ap);
    va_end(ap);
}

static void trace_frame(Lang *L, const Frame *f)
{
    char text[300];
    snprintf(text, sizeof text, "called by '%s'", f->name->name);
    emit(L, LANG_TRACE, f->call, text);
}

/* The call trace, innermost call first, as OpenSCAD's TRACE lines.  Deep recursion shows
 * the innermost TRACE_INNER and outermost TRACE_OUTER calls around a count of the rest;
 * skip_first drops an innermost call already named by the error's own place. */
static void trace(Lang *L, bool skip_first)
{
    const Frame *top = L->frame;
    if (skip_first && top)
        top = top->up;
    size_t n = 0;
    for (const Frame *f = top; f; f = f->up)
        n++;
    size_t i = 0;
    const Atom *same = NULL;  /* the one name of the calls left out, if they share it */
    bool mixed = false;
    for (const Frame *f = top; f; f = f->up, i++) {
        if (n <= TRACE_INNER + TRACE_OUTER + 1 || i < TRACE_INNER || i >= n - TRACE_OUTER) {
            if (i == n - TRACE_OUTER && n > TRACE_INNER + TRACE_OUTER + 1) {
                char text[400];
                size_t k = n - TRACE_INNER - TRACE_OUTER;
                if (!mixed && same)
                    snprintf(text, sizeof text, "... %zu more calls of '%s' ...", k, same->name);
                else
                    snprintf(text, sizeof text, "... %zu more calls ...", k);
                emit(L, LANG_TRACE, (Span){0}, text);
            }
            trace_frame(L, f);
        } else {
            mixed |= same && same != f->name;
            same = f->name;
        }
    }
}

/* After an error: the call trace (skip_call: without the innermost call, which the error's
 * place already names), then the run unwinds. */
_Noreturn static void unwind(Lang *L, bool skip_call)
{
    trace(L, skip_call);
    longjmp(*L->bail, 1);
}

_Noreturn void lang_raise(Lang *L, Span sp, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_vat(L, LANG_ERROR, sp, fmt, ap);
    va_end(ap);
    unwind(L, false);
}

/* Where an error with no span of its own is reported: the innermost call, or else the
 * statement being run; *at_call says which (the trace then skips that call). */
static Span fallback_span(const Lang *L, Span sp, bool *at_call)
{
    *at_call = !sp.line && L->frame;
    return *at_call ? L->frame->call : sp.line ? sp : L->here;
}

_Noreturn void lang_oom(Lang *L, Span sp)
{
    L->stop_parsing = true;
    bool at_call;
    sp = fallback_span(L, sp, &at_call);
    diag_at(L, LANG_ERROR, sp, "out of memory (limit %zu MiB; raise it with --max-memory)",
            L->mem->limit >> 20);
    unwind(L, at_call);
}

_Noreturn void lang_raise_here(Lang *L, const char *fmt, ...)
{
    bool at_call;
    Span sp = fallback_span(L, (Span){0}, &at_call);
    va_list ap;
    va_start(ap, fmt);
    diag_vat(L, LANG_ERROR, sp, fmt, ap);
    va_end(ap);
    unwind(L, at_call);
}
