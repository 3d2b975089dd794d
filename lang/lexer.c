/* lexer.c - source text -> tokens, first stage of the language pipeline.
 * Follows OpenSCAD 2021.01's lexical rules: identifiers may start with a digit, there are no
 * hex literals, `include <f>` and `use <f>` are single tokens.  Never prints: bad input becomes
 * a TOK_ERROR token carrying its message. */
#include "lexer.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

/* ORDER TokKind */
static const char *const tok_names[TOK_COUNT] = {
    "end of file", "invalid token", "number", "string", "identifier",
    "'module'", "'function'", "'if'", "'else'", "'for'", "'let'", "'each'", "'assert'",
    "'echo'", "'true'", "'false'", "'undef'", "'include'", "'use'",
    "'('", "')'", "'['", "']'", "'{'", "'}'",
    "','", "';'", "'='", "'?'", "':'", "'.'",
    "'+'", "'-'", "'*'", "'/'", "'%'", "'^'", "'!'", "'#'",
    "'<'", "'<='", "'>'", "'>='", "'=='", "'!='", "'&&'", "'||'",
};

const char *lex_tok_name(TokKind k)
{
    return (unsigned)k < TOK_COUNT ? tok_names[k] : "?";
}

static const struct { const char *word; TokKind kind; } keywords[] = {
    {"module", TOK_MODULE}, {"function", TOK_FUNCTION}, {"if", TOK_IF}, {"else", TOK_ELSE},
    {"for", TOK_FOR}, {"let", TOK_LET}, {"each", TOK_EACH}, {"assert", TOK_ASSERT},
    {"echo", TOK_ECHO}, {"true", TOK_TRUE}, {"false", TOK_FALSE}, {"undef", TOK_UNDEF},
};

void lex_init(Lexer *lx, const char *src, size_t len, uint32_t file, CsgArena *arena)
{
    lx->src = lx->cur = lx->line_start = src;
    lx->end = src + len;
    lx->file = file;
    lx->line = 1;
    lx->arena = arena;
    if (len >= 3 && !memcmp(src, "\xEF\xBB\xBF", 3))
        lx->cur += 3;  /* a UTF-8 byte order mark, as some editors write: skipped */
}

static bool is_ident_char(int c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '_';
}

static bool is_digit(int c) { return c >= '0' && c <= '9'; }

static Token make(Lexer *lx, TokKind k, const char *start, uint32_t line, const char *ls)
{
    Token t = {0};
    t.kind = k;
    t.span.file = lx->file;
    t.span.line = line;
    t.span.col = (uint32_t)(start - ls) + 1;
    t.span.off = (uint32_t)(start - lx->src);
    t.span.len = (uint32_t)(lx->cur - start);
    t.text = start;
    t.len = (size_t)(lx->cur - start);
    return t;
}

static Token error_tok(Lexer *lx, const char *start, uint32_t line, const char *ls,
                       const char *msg)
{
    Token t = make(lx, TOK_ERROR, start, line, ls);
    t.text = msg;
    t.len = strlen(msg);
    return t;
}

/* An error token whose message is formatted into the arena (static text if that fails). */
static Token error_fmt(Lexer *lx, const char *start, uint32_t line, const char *ls,
                       const char *fmt, ...) __attribute__((format(printf, 5, 6)));
static Token error_fmt(Lexer *lx, const char *start, uint32_t line, const char *ls,
                       const char *fmt, ...)
{
    char buf[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    char *msg = csg_arena_strndup(lx->arena, buf, strlen(buf));
    return error_tok(lx, start, line, ls, msg ? msg : "unexpected character");
}

size_t lex_utf8_len(const char *p, const char *end, unsigned long *cp)
{
    static const unsigned long least[] = {0, 0, 0x80, 0x800, 0x10000};
    const unsigned char *s = (const unsigned char *)p;
    unsigned c = s[0];
    *cp = c;
    if (c < 0x80)
        return 1;
    size_t k = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3
             : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    if (k == 0 || (size_t)(end - p) < k)
        return 0;
    unsigned long v = c & (0x7Fu >> k);
    for (size_t j = 1; j < k; j++) {
        if ((s[j] & 0xC0) != 0x80)
            return 0;
        v = v << 6 | (s[j] & 0x3Fu);
    }
    if (v < least[k] || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF))
        return 0;
    *cp = v;
    return k;
}

static void newline(Lexer *lx)
{
    lx->line++;
    lx->line_start = lx->cur;
}

/* Skips blanks and comments.  Returns an error message for an unclosed block comment. */
static const char *skip_space(Lexer *lx, const char **cstart, uint32_t *cline,
                              const char **cls)
{
    for (;;) {
        const char *p = lx->cur;
        if (p >= lx->end)
            return NULL;
        if (*p == '\n') {
            lx->cur++;
            newline(lx);
        } else if (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\f' || *p == '\v') {
            lx->cur++;
        } else if (*p == '/' && p + 1 < lx->end && p[1] == '/') {
            while (lx->cur < lx->end && *lx->cur != '\n')
                lx->cur++;
        } else if (*p == '/' && p + 1 < lx->end && p[1] == '*') {
            *cstart = p;
            *cline = lx->line;
            *cls = lx->line_start;
            lx->cur += 2;
            for (;;) {
                if (lx->cur >= lx->end)
                    return "unterminated comment: '/*' has no closing '*/'";
                if (*lx->cur == '*' && lx->cur + 1 < lx->end && lx->cur[1] == '/') {
                    lx->cur += 2;
                    break;
                }
                if (*lx->cur++ == '\n')
                    newline(lx);
            }
        } else {
            return NULL;
        }
    }
}

/* Length of the longest number at p: 1, .5, 1., 1e3, 1.5E-2. */
static size_t number_len(const char *p, const char *end)
{
    const char *q = p;
    while (q < end && is_digit(*q))
        q++;
    bool digits = q > p;
    if (q < end && *q == '.') {
        const char *f = q + 1;
        while (f < end && is_digit(*f))
            f++;
        if (f > q + 1 || digits) {
            digits = true;
            q = f;
        }
    }
    if (!digits)
        return 0;
    if (q < end && (*q == 'e' || *q == 'E')) {
        const char *e = q + 1;
        if (e < end && (*e == '+' || *e == '-'))
            e++;
        if (e < end && is_digit(*e)) {
            while (e < end && is_digit(*e))
                e++;
            q = e;
        }
    }
    return (size_t)(q - p);
}

static void put_utf8(char *out, size_t *n, unsigned long cp)
{
    if (cp < 0x80) {
        out[(*n)++] = (char)cp;
    } else if (cp < 0x800) {
        out[(*n)++] = (char)(0xC0 | (cp >> 6));
        out[(*n)++] = (char)(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out[(*n)++] = (char)(0xE0 | (cp >> 12));
        out[(*n)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[(*n)++] = (char)(0x80 | (cp & 0x3F));
    } else {
        out[(*n)++] = (char)(0xF0 | (cp >> 18));
        out[(*n)++] = (char)(0x80 | ((cp >> 12) & 0x3F));
        out[(*n)++] = (char)(0x80 | ((cp >> 6) & 0x3F));
        out[(*n)++] = (char)(0x80 | (cp & 0x3F));
    }
}

static int hexval(int c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* Reads up to n hex digits at p; returns the count read, value in *v. */
static int read_hex(const char *p, const char *end, int n, unsigned long *v)
{
    int i = 0;
    *v = 0;
    while (i < n && p + i < end && hexval(p[i]) >= 0)
        *v = *v * 16 + (unsigned long)hexval(p[i++]);
    return i;
}

/* A string literal, cur just past the opening quote.  Escapes as OpenSCAD decodes them. */
static Token lex_string(Lexer *lx, const char *start, uint32_t line, const char *ls)
{
    const char *p = lx->cur;
    while (p < lx->end && *p != '"') {
        if (*p == '\\' && p + 1 < lx->end)
            p++;
        p++;
    }
    if (p >= lx->end) {
        lx->cur = lx->end;
        Token t = error_tok(lx, start, line, ls,
                            "unterminated string: '\"' has no closing '\"'");
        t.span.len = 1;
        return t;
    }
    /* decoded text is never longer than the source (a 2-char escape gives <= 1 byte,
       \uXXXX (6) <= 3 bytes, \UXXXXXX (8) <= 4 bytes) */
    char *out = csg_arena_alloc(lx->arena, (size_t)(p - lx->cur) + 1);
    if (!out) {
        lx->cur = p + 1;
        return error_tok(lx, start, line, ls, "out of memory");
    }
    size_t n = 0;
    const char *q = lx->cur, *bad = NULL;
    uint32_t bad_line = 0;
    const char *bad_ls = NULL;
    while (q < p) {
        if (*q == '\n') {  /* OpenSCAD drops a newline inside a string */
            q++;
            lx->cur = q;
            newline(lx);
            continue;
        }
        if (*q != '\\') {
            unsigned long cp;
            size_t k = (unsigned char)*q < 0x80 ? 1 : lex_utf8_len(q, p, &cp);
            if (k == 0) {  /* kept as it is, as OpenSCAD does; the parser warns */
                if (!bad) {
                    bad = q;
                    bad_line = lx->line;
                    bad_ls = lx->line_start;
                }
                k = 1;
            }
            memcpy(out + n, q, k);
            n += k;
            q += k;
            continue;
        }
        q++;
        unsigned long v;
        int k;
        switch (*q) {
        case 'n': out[n++] = '\n'; q++; break;
        case 't': out[n++] = '\t'; q++; break;
        case 'r': out[n++] = '\r'; q++; break;
        case '"': out[n++] = '"'; q++; break;
        case '\\': out[n++] = '\\'; q++; break;
        case 'x':
            k = read_hex(q + 1, p, 2, &v);
            if (k == 2 && v <= 0x7F) {
                out[n++] = v == 0 ? ' ' : (char)v;
                q += 3;
            }  /* otherwise the backslash goes and the letters stay, as in OpenSCAD */
            break;
        case 'u':
        case 'U':
            k = read_hex(q + 1, p, *q == 'u' ? 4 : 6, &v);
            if (k == (*q == 'u' ? 4 : 6)) {
                /* NUL, a surrogate or a code point past U+10FFFF becomes a space */
                if (v == 0 || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF))
                    v = ' ';
                put_utf8(out, &n, v);
                q += 1 + k;
            }
            break;
        default:
            break;  /* an unknown escape keeps only its character; \<newline> disappears */
        }
    }
    out[n] = '\0';
    lx->cur = p + 1;
    Token t = make(lx, TOK_STRING, start, line, ls);
    if (t.span.line != lx->line)  /* a multi-line string: underline its first line only */
        t.span.len = 1;
    t.text = out;
    t.len = n;
    if (bad) {
        t.bad.file = lx->file;
        t.bad.line = bad_line;
        t.bad.col = (uint32_t)(bad - bad_ls) + 1;
        t.bad.off = (uint32_t)(bad - lx->src);
        t.bad.len = 1;
        t.bad_byte = (unsigned char)*bad;
    }
    return t;
}

/* After `include` or `use`: blanks, then <path>.  Returns 1 with the path in t, 0 if no
 * '<' follows (the word is a plain name), -1 if the '<' has no '>' on its line. */
static int lex_path(Lexer *lx, Token *t)
{
    const char *p = lx->cur;
    while (p < lx->end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n'))
        p++;
    if (p >= lx->end || *p != '<')
        return 0;
    const char *q = p + 1;
    while (q < lx->end && *q != '>' && *q != '\n')
        q++;
    for (const char *r = lx->cur; r < p; r++)
        if (*r == '\n') {
            lx->cur = r + 1;
            newline(lx);
        }
    if (q >= lx->end || *q != '>') {
        lx->cur = q;  /* the rest of the line is the broken name */
        return -1;
    }
    t->text = csg_arena_strndup(lx->arena, p + 1, (size_t)(q - p - 1));
    t->len = (size_t)(q - p - 1);
    lx->cur = q + 1;
    t->span.len = (uint32_t)(lx->cur - (lx->src + t->span.off));
    if (t->span.len > (uint32_t)(lx->cur - lx->line_start))
        t->span.len = (uint32_t)(lx->cur - lx->line_start);
    return t->text != NULL ? 1 : -1;
}

static Token lex_word(Lexer *lx, const char *start, uint32_t line, const char *ls)
{
    while (lx->cur < lx->end && is_ident_char(*lx->cur))
        lx->cur++;
    Token t = make(lx, TOK_IDENT, start, line, ls);
    if (*start == '$')
        return t;
    for (size_t i = 0; i < sizeof keywords / sizeof keywords[0]; i++)
        if (strlen(keywords[i].word) == t.len && !memcmp(keywords[i].word, start, t.len)) {
            t.kind = keywords[i].kind;
            return t;
        }
    if ((t.len == 7 && !memcmp(start, "include", 7)) || (t.len == 3 && !memcmp(start, "use", 3))) {
        Token p = t;
        p.kind = t.len == 7 ? TOK_INCLUDE : TOK_USE;
        int r = lex_path(lx, &p);
        if (r > 0)
            return p;
        if (r < 0) {
            Token e = error_tok(lx, start, line, ls, t.len == 7
                                ? "missing '>' after the file name of 'include <...'"
                                : "missing '>' after the file name of 'use <...'");
            if (e.span.line != lx->line)  /* the '<' was on a later line */
                e.span.len = t.span.len;
            return e;
        }
    }
    return t;
}

static Token two(Lexer *lx, const char *start, uint32_t line, const char *ls, char next,
                 TokKind pair, TokKind single)
{
    if (lx->cur < lx->end && *lx->cur == next) {
        lx->cur++;
        return make(lx, pair, start, line, ls);
    }
    return make(lx, single, start, line, ls);
}

/* A character that starts no token, cur just past its first byte.  The message names it;
 * a valid UTF-8 character is one token, any other byte is one token of its own. */
static Token unexpected(Lexer *lx, const char *start, uint32_t line, const char *ls)
{
    unsigned c = (unsigned char)*start;
    unsigned long cp;
    size_t k = lex_utf8_len(start, lx->end, &cp);
    if (k > 1)
        lx->cur = start + k;
    if (c == 0)
        return error_tok(lx, start, line, ls, "unexpected NUL byte (a script is text)");
    if (c == '\'')
        return error_tok(lx, start, line, ls,
                         "unexpected single quote (strings are written in double quotes)");
    if (c >= 0x21 && c < 0x7F)
        return error_fmt(lx, start, line, ls, "unexpected character '%c'", (char)c);
    if (c < 0x80)
        return error_fmt(lx, start, line, ls, "unexpected control character 0x%02x", c);
    if (k == 0)
        return error_fmt(lx, start, line, ls, "invalid UTF-8: byte 0x%02x", c);
    if (cp == 0x201C || cp == 0x201D || cp == 0x201E || cp == 0xAB || cp == 0xBB)
        return error_fmt(lx, start, line, ls, "unexpected character '%.*s' (U+%04lX); strings "
                         "are written in straight double quotes \"...\"", (int)k, start, cp);
    if (cp == 0xFEFF)
        return error_tok(lx, start, line, ls, "unexpected byte order mark (U+FEFF)");
    return error_fmt(lx, start, line, ls, "unexpected character '%.*s' (U+%04lX); names are "
                     "ASCII letters, digits and '_'", (int)k, start, cp);
}

Token lex_next(Lexer *lx)
{
    const char *cs = NULL, *cls = NULL;
    uint32_t cline = 0;
    const char *err = skip_space(lx, &cs, &cline, &cls);
    if (err) {
        const char *save = lx->cur;
        lx->cur = cs + 2;
        Token t = error_tok(lx, cs, cline, cls, err);
        lx->cur = save;
        return t;
    }
    const char *start = lx->cur;
    uint32_t line = lx->line;
    const char *ls = lx->line_start;
    if (start >= lx->end)
        return make(lx, TOK_EOF, start, line, ls);
    int c = (unsigned char)*lx->cur++;
    if (is_ident_char(c) || c == '.') {
        size_t nl = number_len(start, lx->end);
        size_t il = 0;
        while (start + il < lx->end && is_ident_char(start[il]))
            il++;
        if (nl > 0 && nl >= il) {
            lx->cur = start + nl;
            Token t = make(lx, TOK_NUMBER, start, line, ls);
            char buf[512];
            size_t k = nl < sizeof buf - 1 ? nl : sizeof buf - 1;
            memcpy(buf, start, k);
            buf[k] = '\0';
            t.num = nl < sizeof buf - 1 ? strtod(buf, NULL) : HUGE_VAL;
            return t;
        }
        if (c == '.')
            return make(lx, TOK_DOT, start, line, ls);
        return lex_word(lx, start, line, ls);
    }
    switch (c) {
    case '$':
        if (lx->cur < lx->end && is_ident_char(*lx->cur))
            return lex_word(lx, start, line, ls);
        return error_tok(lx, start, line, ls, "'$' must be followed by a name");
    case '"': return lex_string(lx, start, line, ls);
    case '(': return make(lx, TOK_LPAREN, start, line, ls);
    case ')': return make(lx, TOK_RPAREN, start, line, ls);
    case '[': return make(lx, TOK_LBRACKET, start, line, ls);
    case ']': return make(lx, TOK_RBRACKET, start, line, ls);
    case '{': return make(lx, TOK_LBRACE, start, line, ls);
    case '}': return make(lx, TOK_RBRACE, start, line, ls);
    case ',': return make(lx, TOK_COMMA, start, line, ls);
    case ';': return make(lx, TOK_SEMI, start, line, ls);
    case '?': return make(lx, TOK_QUESTION, start, line, ls);
    case ':': return make(lx, TOK_COLON, start, line, ls);
    case '+': return make(lx, TOK_PLUS, start, line, ls);
    case '-': return make(lx, TOK_MINUS, start, line, ls);
    case '*': return make(lx, TOK_STAR, start, line, ls);
    case '/': return make(lx, TOK_SLASH, start, line, ls);
    case '%': return make(lx, TOK_PERCENT, start, line, ls);
    case '^': return make(lx, TOK_CARET, start, line, ls);
    case '#': return make(lx, TOK_HASH, start, line, ls);
    case '=': return two(lx, start, line, ls, '=', TOK_EQ, TOK_ASSIGN);
    case '!': return two(lx, start, line, ls, '=', TOK_NE, TOK_BANG);
    case '<': return two(lx, start, line, ls, '=', TOK_LE, TOK_LT);
    case '>': return two(lx, start, line, ls, '=', TOK_GE, TOK_GT);
    case '&':
        if (lx->cur < lx->end && *lx->cur == '&') {
            lx->cur++;
            return make(lx, TOK_AND, start, line, ls);
        }
        return error_tok(lx, start, line, ls, "unexpected character '&' (did you mean '&&'?)");
    case '|':
        if (lx->cur < lx->end && *lx->cur == '|') {
            lx->cur++;
            return make(lx, TOK_OR, start, line, ls);
        }
        return error_tok(lx, start, line, ls, "unexpected character '|' (did you mean '||'?)");
    default:
        return unexpected(lx, start, line, ls);
    }
}
