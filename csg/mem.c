/* mem.c - the one home of heap traffic: counted realloc/free, and the bump arena.
 * Every module allocates through csg_mem_realloc, so limits and accounting live here. */
#include "csg.h"

#include <stdlib.h>
#include <string.h>

void *csg_mem_realloc(CsgMem *m, void *p, size_t old_size, size_t new_size)
{
    if (new_size == 0) {
        csg_mem_free(m, p, old_size);
        return NULL;
    }
    if (m && new_size > old_size && m->limit &&
        m->used - old_size + new_size > m->limit)
        return NULL;
    void *q = realloc(p, new_size);
    if (!q)
        return NULL;
    if (m) {
        m->used = m->used - old_size + new_size;
        if (m->used > m->peak)
            m->peak = m->used;
    }
    return q;
}

void csg_mem_free(CsgMem *m, void *p, size_t size)
{
    if (!p)
        return;
    if (m)
        m->used -= size;
    free(p);
}

/* Arena blocks: a header followed by the payload.  Large requests get a block of their own. */
struct CsgArenaBlock {
    CsgArenaBlock *next;
    size_t size;  /* payload bytes */
    size_t used;
    max_align_t payload[];
};

enum { ARENA_BLOCK = 1 << 16 };

void csg_arena_init(CsgArena *a, CsgMem *mem)
{
    a->mem = mem;
    a->head = NULL;
    a->bytes = 0;
}

void *csg_arena_alloc(CsgArena *a, size_t size)
{
    const size_t align = sizeof(max_align_t);
    size = (size + align - 1) / align * align;
    CsgArenaBlock *b = a->head;
    if (!b || b->size - b->used < size) {
        size_t want = size > ARENA_BLOCK / 4 ? size : ARENA_BLOCK;
        b = csg_mem_realloc(a->mem, NULL, 0, sizeof *b + want);
        if (!b)
            return NULL;
        b->size = want;
        b->used = 0;
        if (want == size && a->head) {
            /* keep the partly used block in front for the small requests that follow */
            b->next = a->head->next;
            a->head->next = b;
        } else {
            b->next = a->head;
            a->head = b;
        }
    }
    void *p = (char *)b->payload + b->used;
    b->used += size;
    a->bytes += size;
    memset(p, 0, size);
    return p;
}

char *csg_arena_strndup(CsgArena *a, const char *s, size_t n)
{
    char *d = csg_arena_alloc(a, n + 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = '\0';
    }
    return d;
}

void csg_arena_fini(CsgArena *a)
{
    CsgArenaBlock *b = a->head;
    while (b) {
        CsgArenaBlock *next = b->next;
        csg_mem_free(a->mem, b, sizeof *b + b->size);
        b = next;
    }
    a->head = NULL;
    a->bytes = 0;
}
