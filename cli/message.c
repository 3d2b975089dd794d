/* message.c - what the driver's commands share: the compiler-style printing of language
 * diagnostics (file:line:col, the source line, a caret under the span, nothing that could
 * drive the terminal), and usage errors. */
#include "cli.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>

/* Length in bytes of the character at s[i] of an n-byte text: a valid UTF-8 sequence, or 1
 * for a byte that starts none.  *safe is false for what must not reach a terminal as it is:
 * control characters (C0, DEL, C1), bytes that are not UTF-8, and the bidirectional
 * overrides that can make a line display differently from what it holds. */
static int char_at(const unsigned char *s, int n, int i, bool *safe)
{
    static const unsigned long least[] = {0, 0, 0x80, 0x800, 0x10000};
    unsigned c = s[i];
    *safe = false;
    if (c < 0x80) {
        *safe = (c >= 0x20 && c != 0x7F) || c == '\t';
        return 1;
    }
    int k = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3
          : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    if (k == 0 || i + k > n)
        return 1;
    unsigned long cp = c & (0x7Fu >> k);
    for (int j = 1; j < k; j++) {
        if ((s[i + j] & 0xC0) != 0x80)
            return 1;
        cp = cp << 6 | (s[i + j] & 0x3Fu);
    }
    if (cp < least[k] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
        return 1;
    *safe = cp >= 0xA0 && cp != 0xFEFF && !(cp >= 0x202A && cp <= 0x202E) &&
            !(cp >= 0x2066 && cp <= 0x2069);
    return k;
}

/* Writes n bytes of s, each unsafe character (see char_at) as U+FFFD; newlines are kept when
 * keep_newlines (multi-line messages). */
static void put_clean(FILE *f, const char *text, int n, bool keep_newlines)
{
    const unsigned char *s = (const unsigned char *)text;
    for (int i = 0; i < n;) {
        bool safe;
        int k = char_at(s, n, i, &safe);
        if (safe || (keep_newlines && s[i] == '\n'))
            fwrite(s + i, 1, (size_t)k, f);
        else
            fputs("\xEF\xBF\xBD", f);
        i += k;
    }
}

/* characters of a long source line shown, and of those the ones before the caret */
enum { SRC_WINDOW = 100, SRC_LEAD = 40 };

/* The source line and a caret line under the message's span.  Columns are bytes in the
 * message; here they become characters, so the caret stands under the right glyph of a
 * UTF-8 line.  A line longer than SRC_WINDOW characters shows a window around the caret. */
static void print_source(FILE *f, const LangMessage *m)
{
    const unsigned char *s = (const unsigned char *)m->src_line;
    int n = m->src_len, a = m->col - 1, b = m->col - 1 + (m->span > 0 ? m->span : 1);
    int cells = 0, ca = -1, cb = -1;
    for (int i = 0; i < n;) {
        bool safe;
        int k = char_at(s, n, i, &safe);
        if (ca < 0 && i + k > a)
            ca = cells;
        if (cb < 0 && i >= b)
            cb = cells;
        cells++;
        i += k;
    }
    if (ca < 0)
        ca = cells;  /* just past the end of the line */
    if (cb <= ca)
        cb = cb < 0 ? (ca < cells ? cells : ca + 1) : ca + 1;
    int from = 0, to = cells;
    if (cells > SRC_WINDOW) {
        from = ca > SRC_LEAD ? ca - SRC_LEAD : 0;
        to = from + SRC_WINDOW < cells ? from + SRC_WINDOW : cells;
        if (to - from < SRC_WINDOW)
            from = to - SRC_WINDOW;
        if (cb > to + 1)
            cb = to + 1;
    }
    fprintf(f, "%5d | %s", m->line, from ? "..." : "");
    int c = 0, start = 0;
    for (int i = 0; i < n && c < to; c++) {
        bool safe;
        int k = char_at(s, n, i, &safe);
        if (c == from)
            start = i;
        i += k;
        if (c + 1 == to || i >= n)
            put_clean(f, m->src_line + start, i - start, false);
    }
    fprintf(f, "%s\n      | %s", to < cells ? "..." : "", from ? "   " : "");
    c = 0;
    for (int i = 0; i < n && c < ca; c++) {
        bool safe;
        int k = char_at(s, n, i, &safe);
        if (c >= from)
            fputc(s[i] == '\t' ? '\t' : ' ', f);
        i += k;
    }
    for (int i = ca; i < cb; i++)
        fputc(i == ca ? '^' : '~', f);
    fputc('\n', f);
}

void cli_print_message(const LangMessage *m, FILE *echo, bool quiet)
{
    if (m->level == LANG_ECHO) {
        if (!quiet)
            fprintf(echo, "ECHO: %s\n", m->text);
        return;
    }
    fflush(stdout);
    static const char *const names[] = {"echo", "warning", "deprecated", "error", "note",
                                        "note"};
    if (m->path && m->line) {
        put_clean(stderr, m->path, (int)strlen(m->path), false);
        fprintf(stderr, ":%d:%d: %s: ", m->line, m->col, names[m->level]);
    } else {
        fprintf(stderr, "qcsg: %s: ", names[m->level]);
    }
    put_clean(stderr, m->text, (int)strlen(m->text), true);
    fputc('\n', stderr);
    if (m->src_line && m->level != LANG_TRACE)
        print_source(stderr, m);
}

bool cli_ends_with(const char *s, const char *suffix)
{
    size_t a = strlen(s), b = strlen(suffix);
    return a >= b && strcasecmp(s + a - b, suffix) == 0;
}

void cli_vusage_error(const char *help, const char *fmt, va_list ap)
{
    fputs("qcsg: error: ", stderr);
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\nTry '%s'.\n", help);
}
