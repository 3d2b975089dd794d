/* import.c - meshes from files for import(): STL (ASCII and binary) and OFF, read into a
 * polyhedron node's arrays in the scene arena.  Equal corners are merged into one point, so
 * the kernel sees the mesh's topology; faces are stored in OpenSCAD's polyhedron winding
 * (clockwise seen from outside), the reverse of both formats' counter-clockwise. */
#include "interp.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* The mesh being read: merged points (a hash of their exact coordinates) and faces. */
typedef struct Reader {
    Lang *L;
    CsgArena *ar;
    const char *text, *p, *end;
    uint32_t line;          /* of p, 1-based, for messages (binary STL: the triangle) */
    const char *unit;       /* "line" or "triangle" */
    double *pts;
    size_t npts, cappts;
    uint32_t *idx, *start;
    size_t nidx, capidx, nfaces, capfaces;
    uint32_t *slots;        /* hash of points: index + 1, 0 empty */
    size_t nslots;
    char *msg;
    size_t msgcap;
    bool failed;
} Reader;

static bool fail(Reader *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
static bool fail(Reader *r, const char *fmt, ...)
{
    if (!r->failed) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(r->msg, r->msgcap, fmt, ap);
        va_end(ap);
    }
    r->failed = true;
    return false;
}

static bool grow(Reader *r, void **p, size_t *cap, size_t need, size_t size)
{
    if (need <= *cap)
        return true;
    size_t ncap = *cap ? *cap * 2 : 1024;
    while (ncap < need)
        ncap *= 2;
    void *np = csg_mem_realloc(r->L->mem, *p, *cap * size, ncap * size);
    if (!np)
        return fail(r, "out of memory");
    *p = np;
    *cap = ncap;
    return true;
}

/* Mixes all 64 bits of each coordinate (corners read from float STL have 29 zero low bits)
 * with the finaliser of MurmurHash3. */
static uint64_t hash_point(const double p[3])
{
    uint64_t b[3], h = 0;
    memcpy(b, p, sizeof b);
    for (int i = 0; i < 3; i++) {
        h ^= b[i] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h ^= h >> 33;
        h *= 0xFF51AFD7ED558CCDull;
        h ^= h >> 33;
    }
    return h;
}

static bool rehash(Reader *r)
{
    size_t n = r->nslots ? r->nslots * 2 : 4096;
    uint32_t *s = csg_mem_realloc(r->L->mem, NULL, 0, n * sizeof *s);
    if (!s)
        return fail(r, "out of memory");
    memset(s, 0, n * sizeof *s);
    for (size_t i = 0; i < r->npts; i++) {
        size_t k = (size_t)hash_point(r->pts + 3 * i) & (n - 1);
        while (s[k])
            k = (k + 1) & (n - 1);
        s[k] = (uint32_t)(i + 1);
    }
    csg_mem_free(r->L->mem, r->slots, r->nslots * sizeof *r->slots);
    r->slots = s;
    r->nslots = n;
    return true;
}

/* The index of point p, added if new (-0 and 0 are the same corner). */
static bool point_index(Reader *r, double p[3], uint32_t *out)
{
    for (int i = 0; i < 3; i++) {
        if (!isfinite(p[i]))
            return fail(r, "%s %u: a coordinate is not a finite number", r->unit,
                        (unsigned)r->line);
        if (p[i] == 0)
            p[i] = 0.0;
    }
    if (2 * (r->npts + 1) > r->nslots && !rehash(r))
        return false;
    size_t k = (size_t)hash_point(p) & (r->nslots - 1);
    for (; r->slots[k]; k = (k + 1) & (r->nslots - 1)) {
        const double *q = r->pts + 3 * (size_t)(r->slots[k] - 1);
        if (q[0] == p[0] && q[1] == p[1] && q[2] == p[2]) {
            *out = r->slots[k] - 1;
            return true;
        }
    }
    if (r->npts >= UINT32_MAX / 2)
        return fail(r, "more than %u points", (unsigned)(UINT32_MAX / 2));
    void *pp = r->pts;
    if (!grow(r, &pp, &r->cappts, 3 * (r->npts + 1), sizeof *r->pts))
        return false;
    r->pts = pp;
    memcpy(r->pts + 3 * r->npts, p, 3 * sizeof *p);
    r->slots[k] = (uint32_t)(r->npts + 1);
    *out = (uint32_t)r->npts++;
    return true;
}

/* Appends a face of k point indices given counter-clockwise, stored reversed. */
static bool add_face(Reader *r, const uint32_t *v, size_t k)
{
    void *pi = r->idx, *ps = r->start;
    if (!grow(r, &pi, &r->capidx, r->nidx + k, sizeof *r->idx))
        return false;
    r->idx = pi;
    if (!grow(r, &ps, &r->capfaces, r->nfaces + 2, sizeof *r->start))
        return false;
    r->start = ps;
    r->start[r->nfaces++] = (uint32_t)r->nidx;
    for (size_t i = k; i-- > 0;)
        r->idx[r->nidx++] = v[i];
    return true;
}

/* ---- STL --------------------------------------------------------------------------------- */

static uint32_t le32(const unsigned char *b)
{
    return (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
}

static float lefloat(const unsigned char *b)
{
    uint32_t u = le32(b);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* 80 bytes of header, a little-endian triangle count, then 50 bytes a triangle: the normal
 * and three corners as 32-bit floats, and two attribute bytes. */
static bool stl_binary(Reader *r)
{
    const unsigned char *b = (const unsigned char *)r->text;
    uint32_t n = le32(b + 80);
    for (uint32_t t = 0; t < n && !r->failed; t++) {
        const unsigned char *f = b + 84 + 50 * (size_t)t;
        uint32_t v[3];
        for (int k = 0; k < 3; k++) {
            double p[3];
            for (int i = 0; i < 3; i++)
                p[i] = (double)lefloat(f + 12 + 12 * k + 4 * i);
            r->line = t + 1;
            r->unit = "triangle";
            if (!point_index(r, p, &v[k]))
                return false;
        }
        add_face(r, v, 3);
    }
    return !r->failed;
}

static void skip_space(Reader *r)
{
    while (r->p < r->end && isspace((unsigned char)*r->p)) {
        r->line += *r->p == '\n';
        r->p++;
    }
}

/* The next word, compared case-insensitively with w. */
static bool word(Reader *r, const char *w)
{
    skip_space(r);
    size_t n = strlen(w);
    if ((size_t)(r->end - r->p) < n || strncasecmp(r->p, w, n) ||
        (r->p + n < r->end && !isspace((unsigned char)r->p[n])))
        return false;
    r->p += n;
    return true;
}

static bool number(Reader *r, double *out)
{
    skip_space(r);
    char *e;
    errno = 0;
    *out = strtod(r->p, &e);
    if (e == r->p || e > r->end)
        return false;
    r->p = e;
    return true;
}

static void skip_line(Reader *r)
{
    while (r->p < r->end && *r->p != '\n')
        r->p++;
}

static bool expect(Reader *r, const char *w)
{
    if (word(r, w))
        return true;
    char got[24];
    size_t n = 0;
    while (r->p + n < r->end && n < sizeof got - 1 && !isspace((unsigned char)r->p[n]))
        n++;
    memcpy(got, r->p, n);
    got[n] = '\0';
    return fail(r, "line %u: expected '%s', found %s%s%s", (unsigned)r->line, w,
                n ? "'" : "", n ? got : "the end of the file", n ? "'" : "");
}

/* solid NAME, then facets "facet normal x y z / outer loop / vertex x y z (3 times) /
 * endloop / endfacet", then endsolid (or the end of the file). */
static bool stl_ascii(Reader *r)
{
    expect(r, "solid");
    skip_line(r);
    while (!r->failed) {
        if (word(r, "endsolid"))
            return true;
        skip_space(r);
        if (r->p >= r->end)
            return true;  /* no endsolid after the last facet: accepted, as OpenSCAD does */
        if (!expect(r, "facet") || !expect(r, "normal"))
            return false;
        double nn[3];
        uint32_t at = r->line;  /* a number missing is reported where the keyword is */
        for (int i = 0; i < 3; i++)
            if (!number(r, &nn[i]))
                return fail(r, "line %u: expected three numbers after 'facet normal'",
                            (unsigned)at);
        if (!expect(r, "outer") || !expect(r, "loop"))
            return false;
        uint32_t v[3];
        for (int k = 0; k < 3; k++) {
            double p[3];
            if (!expect(r, "vertex"))
                return false;
            at = r->line;
            for (int i = 0; i < 3; i++)
                if (!number(r, &p[i]))
                    return fail(r, "line %u: expected three numbers after 'vertex'",
                                (unsigned)at);
            if (!point_index(r, p, &v[k]))
                return false;
        }
        if (!expect(r, "endloop") || !expect(r, "endfacet"))
            return false;
        add_face(r, v, 3);
    }
    return false;
}

static bool starts_solid(const char *s, size_t len)
{
    size_t i = 0;
    while (i < len && isspace((unsigned char)s[i]))
        i++;
    return len - i >= 5 && !strncasecmp(s + i, "solid", 5);
}

static bool read_stl(Reader *r, size_t len)
{
    if (len >= 84) {
        uint64_t n = le32((const unsigned char *)r->text + 80);
        if (84 + 50 * n == len)
            return stl_binary(r);
        if (!starts_solid(r->text, len))
            return fail(r, "a binary STL of %llu triangles has %llu bytes, this file %zu",
                        (unsigned long long)n, (unsigned long long)(84 + 50 * n), len);
    }
    if (!starts_solid(r->text, len))
        return fail(r, "not an STL file: no 'solid' at the start, and too short for binary");
    if (memchr(r->text, '\0', len))
        return fail(r, "an ASCII STL file with a NUL byte");
    return stl_ascii(r);
}

/* ---- OFF --------------------------------------------------------------------------------- */

/* Skips spaces and '#' comments. */
static void off_space(Reader *r)
{
    for (;;) {
        skip_space(r);
        if (r->p < r->end && *r->p == '#')
            skip_line(r);
        else
            return;
    }
}

static bool off_count(Reader *r, const char *what, size_t *out)
{
    off_space(r);
    double d;
    if (!number(r, &d) || !(d >= 0 && d <= UINT32_MAX / 2 && d == floor(d)))
        return fail(r, "line %u: expected the number of %s", (unsigned)r->line, what);
    *out = (size_t)d;
    return true;
}

/* OFF, then the counts of points, faces and edges, the points (x y z), and the faces
 * (k i1 ... ik, anything after them on the line, a colour, ignored). */
static bool read_off(Reader *r)
{
    off_space(r);
    if (!word(r, "OFF"))
        return fail(r, "not an OFF file: it does not start with 'OFF'");
    size_t nv, nf, ne;
    if (!off_count(r, "points", &nv) || !off_count(r, "faces", &nf) ||
        !off_count(r, "edges", &ne))
        return false;
    uint32_t *map = csg_mem_realloc(r->L->mem, NULL, 0, (nv ? nv : 1) * sizeof *map);
    uint32_t *face = NULL;
    size_t capface = 0;
    if (!map)
        return fail(r, "out of memory");
    for (size_t i = 0; i < nv && !r->failed; i++) {
        double p[3];
        off_space(r);
        for (int k = 0; k < 3 && !r->failed; k++)
            if (!number(r, &p[k]))
                fail(r, "line %u: expected point %zu's three coordinates", (unsigned)r->line,
                     i);
        if (!r->failed)
            point_index(r, p, &map[i]);
    }
    for (size_t f = 0; f < nf && !r->failed; f++) {
        size_t k;
        if (!off_count(r, "corners of a face", &k))
            break;
        void *fp = face;
        if (!grow(r, &fp, &capface, k + 1, sizeof *face))
            break;
        face = fp;
        for (size_t j = 0; j < k && !r->failed; j++) {
            double d;
            if (!number(r, &d) || !(d >= 0 && d < (double)nv && d == floor(d)))
                fail(r, "line %u: face %zu: expected a point index from 0 to %zu",
                     (unsigned)r->line, f, nv ? nv - 1 : 0);
            else
                face[j] = map[(size_t)d];
        }
        skip_line(r);
        if (!r->failed)
            add_face(r, face, k);
    }
    csg_mem_free(r->L->mem, map, (nv ? nv : 1) * sizeof *map);
    csg_mem_free(r->L->mem, face, capface * sizeof *face);
    return !r->failed;
}

/* ---- the node ---------------------------------------------------------------------------- */

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), k = strlen(suffix);
    return n >= k && !strcasecmp(s + n - k, suffix);
}

/* Copies the reader's arrays into the scene arena as n's points and faces. */
static bool to_node(Reader *r, CsgNode *n)
{
    CsgArena *ar = &r->L->scene->arena;
    double *p = csg_arena_alloc(ar, (r->npts ? r->npts : 1) * 3 * sizeof *p);
    uint32_t *idx = csg_arena_alloc(ar, (r->nidx ? r->nidx : 1) * sizeof *idx);
    uint32_t *st = csg_arena_alloc(ar, (r->nfaces + 1) * sizeof *st);
    if (!p || !idx || !st)
        return fail(r, "out of memory");
    if (r->npts)
        memcpy(p, r->pts, r->npts * 3 * sizeof *p);
    if (r->nidx)
        memcpy(idx, r->idx, r->nidx * sizeof *idx);
    if (r->nfaces)
        memcpy(st, r->start, r->nfaces * sizeof *st);
    st[r->nfaces] = (uint32_t)r->nidx;
    n->u.poly.points = p;
    n->u.poly.npoints = r->npts;
    n->u.poly.indices = idx;
    n->u.poly.face_start = st;
    n->u.poly.nfaces = r->nfaces;
    return true;
}

/* The whole file in one allocation of its size (+ a NUL), owned by L->mem: a mesh file can
 * be large, and growing a buffer by doubling would copy it over and over. */
static char *read_whole(Lang *L, const char *path, size_t *len, char *msg, size_t cap)
{
    errno = 0;
    FILE *f = fopen(path, "rb");
    struct stat st;
    if (!f || fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
        snprintf(msg, cap, "cannot read '%s': %s", path,
                 !f || errno ? strerror(errno) : "not a regular file");
        if (f)
            fclose(f);
        return NULL;
    }
    size_t n = (size_t)st.st_size;
    char *buf = csg_mem_realloc(L->mem, NULL, 0, n + 1);
    if (!buf) {
        fclose(f);
        snprintf(msg, cap, "out of memory reading '%s' (%zu bytes)", path, n);
        return NULL;
    }
    size_t got = fread(buf, 1, n, f);
    bool bad = got != n || ferror(f);
    int e = errno;
    fclose(f);
    if (bad) {
        csg_mem_free(L->mem, buf, n + 1);
        snprintf(msg, cap, "cannot read '%s': %s", path, e ? strerror(e) : "it changed size");
        return NULL;
    }
    buf[n] = '\0';
    *len = n;
    return buf;
}

bool import_mesh(Lang *L, const char *path, CsgNode *n, char *msg, size_t cap)
{
    bool stl = ends_with(path, ".stl"), off = ends_with(path, ".off");
    if (!stl && !off) {
        snprintf(msg, cap, "qcsg imports .stl and .off files only");
        return false;
    }
    size_t len;
    char *text = read_whole(L, path, &len, msg, cap);
    if (!text)
        return false;
    Reader r = {0};
    r.L = L;
    r.text = r.p = text;
    r.end = text + len;
    r.line = 1;
    r.unit = "line";
    r.msg = msg;
    r.msgcap = cap;
    bool ok = stl ? read_stl(&r, len) : read_off(&r);
    if (ok && r.nfaces == 0)
        ok = fail(&r, "the file holds no face");
    if (ok)
        ok = to_node(&r, n);
    csg_mem_free(L->mem, text, len + 1);
    csg_mem_free(L->mem, r.pts, r.cappts * sizeof *r.pts);
    csg_mem_free(L->mem, r.idx, r.capidx * sizeof *r.idx);
    csg_mem_free(L->mem, r.start, r.capfaces * sizeof *r.start);
    csg_mem_free(L->mem, r.slots, r.nslots * sizeof *r.slots);
    return ok;
}
