/* mem.c - the one home of heap traffic: counted realloc/free, and the bump arena.
 * Every module allocates through csg_mem_realloc, so limits and accounting live here. */
#include "csg.h"

#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>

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

/* Arena blocks: a header followed by the payload.  Blocks grow geometrically from 64 KiB to
 * 8 MiB; blocks of 2 MiB and more are aligned to 2 MiB and offered to the kernel as huge
 * pages, since a million-node scene otherwise spends half its time in page faults. */
struct CsgArenaBlock {
    CsgArenaBlock *next;
    size_t size;  /* payload bytes */
    size_t used;
    bool huge;    /* mapped from the kernel (munmap'd, not realloc'd): its pages come zeroed,
                     so what lies past `used` needs no memset */
    max_align_t payload[];
};

enum { ARENA_FIRST = 1 << 16, ARENA_MAX = 1 << 23, HUGE_PAGE = 1 << 21 };

void csg_arena_init(CsgArena *a, CsgMem *mem)
{
    a->mem = mem;
    a->head = NULL;
    a->bytes = 0;
}

/* total bytes (a multiple of HUGE_PAGE) aligned to HUGE_PAGE, fresh from the kernel and so
 * zeroed; NULL when refused.  The unaligned ends of a larger mapping are given back. */
static void *map_aligned(size_t total)
{
    char *m = mmap(NULL, total + HUGE_PAGE, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                   -1, 0);
    if (m == MAP_FAILED)
        return NULL;
    size_t head = (HUGE_PAGE - (uintptr_t)m % HUGE_PAGE) % HUGE_PAGE;
    if (head)
        munmap(m, head);
    if (HUGE_PAGE - head)
        munmap(m + head + total, HUGE_PAGE - head);
    return m + head;
}

static CsgArenaBlock *block_new(CsgArena *a, size_t want)
{
    size_t total = sizeof(CsgArenaBlock) + want;
    CsgArenaBlock *b;
    if (total >= HUGE_PAGE) {
        total = (total + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE;
        if (a->mem && a->mem->limit && a->mem->used + total > a->mem->limit)
            return NULL;
        void *p = map_aligned(total);
        if (!p)
            return NULL;
#ifdef MADV_HUGEPAGE
        madvise(p, total, MADV_HUGEPAGE);  /* advice only: failure changes nothing */
#endif
        if (a->mem) {
            a->mem->used += total;
            if (a->mem->used > a->mem->peak)
                a->mem->peak = a->mem->used;
        }
        b = p;
        b->huge = true;
    } else {
        b = csg_mem_realloc(a->mem, NULL, 0, total);
        if (!b)
            return NULL;
        b->huge = false;
    }
    b->size = total - sizeof *b;
    b->used = 0;
    return b;
}

void *csg_arena_alloc(CsgArena *a, size_t size)
{
    const size_t align = sizeof(max_align_t);
    size = (size + align - 1) / align * align;
    CsgArenaBlock *b = a->head;
    if (!b || b->size - b->used < size) {
        size_t grow = b ? b->size * 2 : ARENA_FIRST;
        if (grow > ARENA_MAX)
            grow = ARENA_MAX;
        bool alone = size > grow / 4;
        b = block_new(a, alone ? size : grow);
        if (!b)
            return NULL;
        if (alone && a->head) {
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
    if (!b->huge)
        memset(p, 0, size);  /* a mapped block's untouched pages are zero already */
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
        size_t total = sizeof *b + b->size;
        if (b->huge) {
            if (a->mem)
                a->mem->used -= total;
            munmap(b, total);
        } else {
            csg_mem_free(a->mem, b, total);
        }
        b = next;
    }
    a->head = NULL;
    a->bytes = 0;
}
