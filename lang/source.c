/* source.c - loading script files: reading, line tables, include/use search, and the atom
 * table that interns every name the lexer sees. */
#include "interp.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- atoms ------------------------------------------------------------------------------- */

static uint32_t hash_bytes(const char *s, size_t n)
{
    uint32_t h = 2166136261u;  /* FNV-1a */
    for (size_t i = 0; i < n; i++)
        h = (h ^ (unsigned char)s[i]) * 16777619u;
    return h;
}

static bool atoms_grow(AtomTable *t)
{
    size_t n = t->nbuckets ? t->nbuckets * 2 : 256;
    Atom **b = csg_mem_realloc(t->mem, NULL, 0, n * sizeof *b);
    if (!b)
        return false;
    memset(b, 0, n * sizeof *b);
    for (size_t i = 0; i < t->nbuckets; i++)
        for (Atom *a = t->buckets[i], *next; a; a = next) {
            next = a->next;
            a->next = b[a->hash & (n - 1)];
            b[a->hash & (n - 1)] = a;
        }
    csg_mem_free(t->mem, t->buckets, t->nbuckets * sizeof *b);
    t->buckets = b;
    t->nbuckets = n;
    return true;
}

const Atom *atom_intern(AtomTable *t, const char *name, size_t len)
{
    uint32_t h = hash_bytes(name, len);
    if (t->nbuckets) {
        for (Atom *a = t->buckets[h & (t->nbuckets - 1)]; a; a = a->next)
            if (a->hash == h && a->len == len && !memcmp(a->name, name, len))
                return a;
    }
    if (t->count >= t->nbuckets / 2 && !atoms_grow(t))
        return NULL;
    Atom *a = csg_arena_alloc(t->arena, sizeof *a);
    char *copy = csg_arena_strndup(t->arena, name, len);
    if (!a || !copy)
        return NULL;
    a->name = copy;
    a->len = (uint32_t)len;
    a->hash = h;
    a->dollar = len > 0 && name[0] == '$';
    a->lexical = len == 9 && memcmp(name, "$children", 9) == 0;
    a->per_call = len == 15 && memcmp(name, "$parent_modules", 15) == 0;
    a->next = t->buckets[h & (t->nbuckets - 1)];
    t->buckets[h & (t->nbuckets - 1)] = a;
    t->count++;
    return a;
}

void atom_table_fini(AtomTable *t)
{
    csg_mem_free(t->mem, t->buckets, t->nbuckets * sizeof *t->buckets);
    t->buckets = NULL;
    t->nbuckets = t->count = 0;
}

/* ---- files ------------------------------------------------------------------------------- */

#define SOURCE_MAX_BYTES ((size_t)1 << 31)

char *source_read(Lang *L, const char *path, size_t *len, const char **err)
{
    FILE *f = strcmp(path, "-") ? fopen(path, "rb") : stdin;
    if (!f) {
        *err = strerror(errno);
        return NULL;
    }
    struct stat st;
    if (f != stdin && fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        *err = "is a directory";
        return NULL;
    }
    size_t cap = 1 << 14, n = 0;
    char *buf = csg_mem_realloc(L->mem, NULL, 0, cap);
    while (buf) {
        size_t got = fread(buf + n, 1, cap - n - 1, f);
        n += got;
        if (n < cap - 1) {
            if (ferror(f)) {
                csg_mem_free(L->mem, buf, cap);
                buf = NULL;
                *err = strerror(errno ? errno : EIO);
                if (f != stdin)
                    fclose(f);
                return NULL;
            }
            break;
        }
        if (cap >= SOURCE_MAX_BYTES) {  /* spans hold 32-bit offsets */
            csg_mem_free(L->mem, buf, cap);
            if (f != stdin)
                fclose(f);
            *err = "larger than 2 GiB, the most a script may hold";
            return NULL;
        }
        char *nb = csg_mem_realloc(L->mem, buf, cap, cap * 2);
        if (!nb) {
            csg_mem_free(L->mem, buf, cap);
            buf = NULL;
            break;
        }
        buf = nb;
        cap *= 2;
    }
    if (f != stdin)
        fclose(f);
    if (!buf) {
        *err = "out of memory";
        return NULL;
    }
    /* shrink to len + 1 so the owner can free it knowing only the length */
    char *fit = csg_mem_realloc(L->mem, buf, cap, n + 1);
    if (fit)
        buf = fit;
    else
        L->mem->used -= cap - (n + 1);  /* keep the books right; the slack stays allocated */
    buf[n] = '\0';
    *len = n;
    return buf;
}

static char *dir_of(Lang *L, const char *path)
{
    const char *slash = strrchr(path, '/');
    if (!slash)
        return csg_arena_strndup(&L->parse, ".", 1);
    if (slash == path)
        return csg_arena_strndup(&L->parse, "/", 1);
    return csg_arena_strndup(&L->parse, path, (size_t)(slash - path));
}

/* The segments of path after folder cwd (for a relative path; NULL: none), lexically
 * normalised ("." dropped, "x/.." folded) into seg[0..*n) (pointers into buf). */
static void path_segments(const char *cwd, const char *path, char *buf, size_t len,
                          const char **seg, size_t *n, size_t max)
{
    snprintf(buf, len, "%s/%s", path[0] == '/' || !cwd ? "" : cwd, path);
    *n = 0;
    char *save = NULL;
    for (char *t = strtok_r(buf, "/", &save); t; t = strtok_r(NULL, "/", &save)) {
        if (!strcmp(t, "."))
            continue;
        if (!strcmp(t, "..") && *n > 0 && strcmp(seg[*n - 1], ".."))
            (*n)--;
        else if (*n < max)
            seg[(*n)++] = t;
    }
}

char *source_path_from_main(Lang *L, const char *path, CsgArena *arena, Span sp)
{
    enum { SEGS = 256 };
    char cwd[4096], a[4096], b[4096];
    const char *dir = L->sources[L->main_file]->dir, *sa[SEGS], *sb[SEGS];
    bool mixed = (path[0] == '/') != (dir[0] == '/');
    const char *base = mixed && getcwd(cwd, sizeof cwd) ? cwd : NULL;
    size_t na, nb, k = 0, used = 0;
    path_segments(base, dir, a, sizeof a, sa, &na, SEGS);
    path_segments(base, path, b, sizeof b, sb, &nb, SEGS);
    while (k < na && k < nb && !strcmp(sa[k], sb[k]))
        k++;
    char out[4096];
    out[0] = 0;
    for (size_t i = k; i < na && used + 4 < sizeof out; i++)
        used += (size_t)snprintf(out + used, sizeof out - used, "../");
    for (size_t i = k; i < nb && used < sizeof out; i++)
        used += (size_t)snprintf(out + used, sizeof out - used, "%s%s", sb[i],
                                 i + 1 < nb ? "/" : "");
    char *r = csg_arena_strndup(arena, out, strlen(out));
    if (!r)
        lang_oom(L, sp);
    return r;
}

const char *source_from_main(Lang *L, uint32_t file)
{
    return source_path_from_main(L, L->sources[file]->path, &L->parse, (Span){0});
}

uint32_t source_add(Lang *L, const char *path, const char *display, char *text, size_t len)
{
    if (L->nsources == L->capsources) {
        size_t ncap = L->capsources ? L->capsources * 2 : 8;
        Source **n = csg_arena_alloc(&L->parse, ncap * sizeof *n);
        if (!n)
            lang_oom(L, (Span){0});
        if (L->nsources)
            memcpy(n, L->sources, L->nsources * sizeof *n);
        L->sources = n;
        L->capsources = ncap;
    }
    Source *s = csg_arena_alloc(&L->parse, sizeof *s);
    if (!s)
        lang_oom(L, (Span){0});
    s->path = csg_arena_strndup(&L->parse, path, strlen(path));
    s->display = csg_arena_strndup(&L->parse, display, strlen(display));
    s->dir = dir_of(L, path);
    s->text = text;
    s->len = len;
    size_t nl = 1;
    for (size_t i = 0; i < len; i++)
        nl += text[i] == '\n';
    s->lines = csg_arena_alloc(&L->parse, nl * sizeof *s->lines);
    if (!s->path || !s->display || !s->dir || !s->lines)
        lang_oom(L, (Span){0});
    s->nlines = 0;
    s->lines[s->nlines++] = 0;
    for (size_t i = 0; i < len; i++)
        if (text[i] == '\n')
            s->lines[s->nlines++] = (uint32_t)(i + 1);
    L->sources[L->nsources] = s;
    return (uint32_t)L->nsources++;
}

static bool is_file(const char *p)
{
    struct stat st;
    return stat(p, &st) == 0 && S_ISREG(st.st_mode);
}

static char *try_in(Lang *L, const char *dir, const char *name)
{
    size_t n = strlen(dir) + strlen(name) + 2;
    char *p = csg_arena_alloc(&L->parse, n);
    if (!p)
        lang_oom(L, (Span){0});
    if (strcmp(dir, ".") == 0)
        snprintf(p, n, "%s", name);
    else
        snprintf(p, n, "%s/%s", dir, name);
    return is_file(p) ? p : NULL;
}

char *source_find(Lang *L, uint32_t from_file, const char *name)
{
    if (name[0] == '/')
        return is_file(name) ? csg_arena_strndup(&L->parse, name, strlen(name)) : NULL;
    char *p = try_in(L, L->sources[from_file]->dir, name);
    for (size_t i = 0; !p && i < L->opt->nlibpath; i++)
        p = try_in(L, L->opt->libpath[i], name);
    return p;
}
