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

void diag_vat(Lang *L, LangLevel lv, Span sp, const char *fmt, va_list ap)
{
    char text[1024];
    vsnprintf(text, sizeof text, fmt, ap);
    bool strict_stop = false;
    if (lv == LANG_WARNING && L->opt->strict) {
        lv = LANG_ERROR;
        strict_stop = L->evaluating;
    }
    if (lv == LANG_ERROR)
        L->nerrors++;
    else if (lv == LANG_WARNING)
        L->nwarnings++;
    emit(L, lv, sp, text);
    if (lv != LANG_NOTE && lv != LANG_TRACE && lv != LANG_ECHO && sp.line) {
        /* the include chain, innermost first */
        uint32_t f = sp.file;
        int guard = 0;
        while (f < L->nsources && L->sources[f]->included_from && guard++ < 100) {
            emit(L, LANG_NOTE, L->sources[f]->included_at, "included from here");
            f = L->sources[f]->included_from - 1;
        }
    }
    if (strict_stop) {
        emit(L, LANG_NOTE, sp, "a warning is an error under --strict");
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

static void trace(Lang *L)
{
    int n = 0;
    for (Frame *f = L->frame; f; f = f->up) {
        if (++n > 20) {
            size_t rest = 0;
            for (; f; f = f->up)
                rest++;
            char text[64];
            snprintf(text, sizeof text, "... and %zu more calls", rest);
            emit(L, LANG_TRACE, (Span){0}, text);
            break;
        }
        char text[300];
        snprintf(text, sizeof text, "called by '%s'", f->name->name);
        emit(L, LANG_TRACE, f->call, text);
    }
}

_Noreturn void lang_raise(Lang *L, Span sp, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    diag_vat(L, LANG_ERROR, sp, fmt, ap);
    va_end(ap);
    trace(L);
    longjmp(*L->bail, 1);
}

_Noreturn void lang_oom(Lang *L, Span sp)
{
    L->stop_parsing = true;
    lang_raise(L, sp, "out of memory (limit %zu MiB; raise it with --max-memory)",
               L->mem->limit >> 20);
}
