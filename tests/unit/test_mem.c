/* test_mem.c - unit tests of csg/'s memory and scene model: the counted realloc and its
 * limit, the scene arena (alignment, zeroing, large blocks, strndup), scene nodes and kind
 * names, and the 4x4 matrix product. */
#include "csg.h"

#include <criterion/criterion.h>
#include <stdint.h>
#include <string.h>

/* Under AddressSanitizer an impossible malloc aborts the process (unless the environment
 * says allocator_may_return_null=1), so the exhaustion test is skipped there. */
#if defined(__SANITIZE_ADDRESS__)
#define TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TEST_ASAN 1
#endif
#endif

/* ---- csg_mem_realloc ------------------------------------------------------------------- */

Test(mem_realloc, counts_allocations_and_frees)
{
    CsgMem m = {0};
    char *p = csg_mem_realloc(&m, NULL, 0, 100);
    cr_assert_not_null(p);
    cr_expect_eq(m.used, 100);
    cr_expect_eq(m.peak, 100);
    char *q = csg_mem_realloc(&m, NULL, 0, 28);
    cr_assert_not_null(q);
    cr_expect_eq(m.used, 128);
    cr_expect_eq(m.peak, 128);
    csg_mem_free(&m, p, 100);
    cr_expect_eq(m.used, 28);
    cr_expect_eq(m.peak, 128, "peak keeps the high-water mark");
    csg_mem_free(&m, q, 28);
    cr_expect_eq(m.used, 0);
}

Test(mem_realloc, grow_and_shrink_keep_contents_and_count)
{
    CsgMem m = {0};
    unsigned char *p = csg_mem_realloc(&m, NULL, 0, 16);
    cr_assert_not_null(p);
    for (int i = 0; i < 16; i++)
        p[i] = (unsigned char)(i + 1);
    p = csg_mem_realloc(&m, p, 16, 4096);
    cr_assert_not_null(p);
    cr_expect_eq(m.used, 4096);
    for (int i = 0; i < 16; i++)
        cr_expect_eq(p[i], i + 1, "byte %d lost in the move", i);
    p = csg_mem_realloc(&m, p, 4096, 8);
    cr_assert_not_null(p);
    cr_expect_eq(m.used, 8);
    cr_expect_eq(m.peak, 4096);
    for (int i = 0; i < 8; i++)
        cr_expect_eq(p[i], i + 1);
    cr_expect_null(csg_mem_realloc(&m, p, 8, 0), "new size 0 frees and returns NULL");
    cr_expect_eq(m.used, 0);
}

Test(mem_realloc, null_counter_and_null_free_are_fine)
{
    void *p = csg_mem_realloc(NULL, NULL, 0, 64);
    cr_assert_not_null(p);
    memset(p, 0x5a, 64);
    p = csg_mem_realloc(NULL, p, 64, 128);
    cr_assert_not_null(p);
    csg_mem_free(NULL, p, 128);

    CsgMem m = {0};
    m.used = 7;  /* freeing NULL must not touch the count */
    csg_mem_free(&m, NULL, 100);
    cr_expect_eq(m.used, 7);
}

Test(mem_realloc, limit_is_inclusive)
{
    CsgMem m = {.limit = 1000};
    void *a = csg_mem_realloc(&m, NULL, 0, 600);
    cr_assert_not_null(a);
    void *b = csg_mem_realloc(&m, NULL, 0, 400);
    cr_assert_not_null(b, "reaching the limit exactly is allowed");
    cr_expect_eq(m.used, 1000);
    cr_expect_null(csg_mem_realloc(&m, NULL, 0, 1), "one byte past the limit fails");
    cr_expect_eq(m.used, 1000);
    cr_expect_eq(m.peak, 1000);
    csg_mem_free(&m, a, 600);
    csg_mem_free(&m, b, 400);
    cr_expect_eq(m.used, 0);
}

Test(mem_realloc, failed_growth_keeps_the_old_block)
{
    CsgMem m = {.limit = 256};
    char *p = csg_mem_realloc(&m, NULL, 0, 200);
    cr_assert_not_null(p);
    memcpy(p, "still here", 11);
    char *q = csg_mem_realloc(&m, p, 200, 300);
    cr_expect_null(q, "growth past the limit must fail");
    cr_expect_eq(m.used, 200, "a failed realloc changes no count");
    cr_expect_str_eq(p, "still here", "the old block stays valid and owned by the caller");
    /* growing within the limit (counting the old block as given back) works */
    q = csg_mem_realloc(&m, p, 200, 256);
    cr_assert_not_null(q);
    cr_expect_str_eq(q, "still here");
    cr_expect_eq(m.used, 256);
    csg_mem_free(&m, q, 256);
    cr_expect_eq(m.used, 0);
}

Test(mem_realloc, shrinking_works_even_above_the_limit)
{
    CsgMem m = {0};
    char *p = csg_mem_realloc(&m, NULL, 0, 500);
    cr_assert_not_null(p);
    m.limit = 100;  /* a limit lowered below what is live must still let memory go back */
    char *q = csg_mem_realloc(&m, p, 500, 50);
    cr_assert_not_null(q);
    cr_expect_eq(m.used, 50);
    csg_mem_free(&m, q, 50);
}

Test(mem_realloc, system_exhaustion_returns_null)
{
#ifdef TEST_ASAN
    cr_skip_test("AddressSanitizer aborts on impossible allocations");
#endif
    CsgMem m = {0};
    void *p = csg_mem_realloc(&m, NULL, 0, SIZE_MAX / 2);
    cr_expect_null(p);
    cr_expect_eq(m.used, 0);
    cr_expect_eq(m.peak, 0);
}

/* ---- CsgArena ---------------------------------------------------------------------------- */

static bool all_zero(const void *p, size_t n)
{
    const unsigned char *c = p;
    for (size_t i = 0; i < n; i++)
        if (c[i])
            return false;
    return true;
}

static bool aligned(const void *p)
{
    return (uintptr_t)p % _Alignof(max_align_t) == 0;
}

Test(arena, alignment_of_every_size)
{
    CsgMem m = {0};
    CsgArena a;
    csg_arena_init(&a, &m);
    for (size_t size = 1; size <= 257; size++) {
        void *p = csg_arena_alloc(&a, size);
        cr_assert_not_null(p);
        cr_expect(aligned(p), "size %zu: %p is not aligned for max_align_t", size, p);
        memset(p, 0xff, size);
    }
    cr_expect_gt(m.used, 0);
    csg_arena_fini(&a);
    cr_expect_eq(m.used, 0);
    cr_expect_eq(a.bytes, 0);
}

/* bytes grows by at least each request, rounded so that the next request stays aligned;
 * consecutive small requests come from one block, in order. */
Test(arena, bytes_counts_rounded_sizes_and_allocations_are_adjacent)
{
    CsgMem m = {0};
    CsgArena a;
    csg_arena_init(&a, &m);
    const size_t al = _Alignof(max_align_t);
    const size_t sizes[] = {1, 24, al + 1, 3, 100, 7};
    for (size_t i = 0; i < sizeof sizes / sizeof *sizes; i++) {
        size_t before = a.bytes;
        char *p = csg_arena_alloc(&a, sizes[i]);
        cr_assert_not_null(p);
        size_t step = a.bytes - before;
        cr_expect_geq(step, sizes[i]);
        cr_expect_lt(step, sizes[i] + 64, "size %zu cost %zu bytes", sizes[i], step);
        cr_expect_eq(step % al, 0);
        char *q = csg_arena_alloc(&a, 1);
        cr_assert_not_null(q);
        cr_expect_eq(q - p, (ptrdiff_t)step, "a bump allocator hands out memory in order");
    }
    csg_arena_fini(&a);
}

/* Dirty memory is handed back to malloc, then the arena must still give zeroes. */
Test(arena, memory_is_zeroed_even_when_reused)
{
    CsgMem m = {0};
    CsgArena a;
    csg_arena_init(&a, &m);
    for (int i = 0; i < 64; i++)
        memset(csg_arena_alloc(&a, 1000), 0xa5, 1000);
    csg_arena_fini(&a);
    void *dirty = csg_mem_realloc(NULL, NULL, 0, 200000);
    cr_assert_not_null(dirty);
    memset(dirty, 0xa5, 200000);
    csg_mem_free(NULL, dirty, 200000);

    csg_arena_init(&a, &m);
    for (int i = 0; i < 64; i++) {
        void *p = csg_arena_alloc(&a, 1000);
        cr_assert_not_null(p);
        cr_expect(all_zero(p, 1000), "allocation %d is not zeroed", i);
    }
    void *big = csg_arena_alloc(&a, 150000);
    cr_assert_not_null(big);
    cr_expect(all_zero(big, 150000));
    csg_arena_fini(&a);
    cr_expect_eq(m.used, 0);
}

Test(arena, large_block_keeps_the_current_block_for_small_requests)
{
    CsgMem m = {0};
    CsgArena a;
    csg_arena_init(&a, &m);
    char *s1 = csg_arena_alloc(&a, 16);
    size_t step = a.bytes;
    size_t before = m.used;
    char *big = csg_arena_alloc(&a, 1 << 20);  /* more than a quarter of any growth step */
    cr_assert(s1 && big);
    cr_expect_geq(m.used - before, (size_t)1 << 20, "the large request got its own block");
    memset(big, 0x11, (size_t)1 << 20);
    char *s2 = csg_arena_alloc(&a, 16);
    cr_assert_not_null(s2);
    cr_expect_eq(s2 - s1, (ptrdiff_t)step,
                 "small requests after a large one still fill the partly used block");
    csg_arena_fini(&a);
    cr_expect_eq(m.used, 0);
}

/* 2 MiB and more takes the huge-page path (posix_memalign), with its own accounting. */
Test(arena, huge_blocks_are_counted_zeroed_and_freed)
{
    CsgMem m = {0};
    CsgArena a;
    csg_arena_init(&a, &m);
    size_t n = (size_t)5 << 20;
    unsigned char *p = csg_arena_alloc(&a, n);
    cr_assert_not_null(p);
    cr_expect(aligned(p));
    cr_expect_geq(m.used, n);
    cr_expect_eq(m.peak, m.used);
    cr_expect(all_zero(p, n));
    memset(p, 0x77, n);  /* the whole block is writable (ASan checks the bounds) */
    cr_expect_eq(p[n - 1], 0x77);
    unsigned char *q = csg_arena_alloc(&a, n);
    cr_assert_not_null(q);
    cr_expect(q + n <= p || p + n <= q, "two huge blocks overlap");
    for (int i = 0; i < 1000; i++)
        cr_assert_not_null(csg_arena_alloc(&a, 4000));
    cr_expect_geq(a.bytes, 2 * n + 1000 * 4000);
    csg_arena_fini(&a);
    cr_expect_eq(m.used, 0);
    cr_expect_null(a.head);
}

Test(arena, limit_makes_alloc_fail_cleanly)
{
    CsgMem m = {.limit = (size_t)3 << 20};
    CsgArena a;
    csg_arena_init(&a, &m);
    cr_assert_not_null(csg_arena_alloc(&a, 100));
    size_t used = m.used;
    cr_expect_null(csg_arena_alloc(&a, (size_t)4 << 20), "huge block past the limit");
    cr_expect_eq(m.used, used);
    cr_expect_null(csg_arena_alloc(&a, (size_t)1 << 40), "absurd request");
    cr_expect_eq(m.used, used);
    /* small allocations still work after the failures */
    cr_expect_not_null(csg_arena_alloc(&a, 100));
    csg_arena_fini(&a);
    cr_expect_eq(m.used, 0);

    CsgMem tiny = {.limit = 1000};  /* less than the first block */
    csg_arena_init(&a, &tiny);
    cr_expect_null(csg_arena_alloc(&a, 8));
    cr_expect_eq(tiny.used, 0);
    csg_arena_fini(&a);
}

Test(arena, strndup_copies_n_bytes_and_terminates)
{
    CsgMem m = {0};
    CsgArena a;
    csg_arena_init(&a, &m);
    const char src[] = "sphere(r = 5)";
    char *s = csg_arena_strndup(&a, src, 6);
    cr_assert_not_null(s);
    cr_expect_str_eq(s, "sphere");
    cr_expect_neq(s, src);
    char *e = csg_arena_strndup(&a, src, 0);
    cr_assert_not_null(e);
    cr_expect_str_eq(e, "");
    /* embedded NULs are copied as bytes: n counts, not strlen */
    char *z = csg_arena_strndup(&a, "a\0b", 3);
    cr_assert_not_null(z);
    cr_expect_eq(memcmp(z, "a\0b\0", 4), 0);
    csg_arena_fini(&a);
}

Test(arena, null_counter_and_double_fini)
{
    CsgArena a;
    csg_arena_init(&a, NULL);
    cr_assert_not_null(csg_arena_alloc(&a, 10));
    cr_assert_not_null(csg_arena_alloc(&a, (size_t)3 << 20));
    csg_arena_fini(&a);
    csg_arena_fini(&a);  /* fini leaves an empty arena */
    cr_expect_null(a.head);
}

/* ---- Scene nodes and kinds ---------------------------------------------------------------- */

Test(scene, new_scene_is_empty_and_charged)
{
    CsgMem m = {0};
    CsgScene *s = csg_scene_new(&m);
    cr_assert_not_null(s);
    cr_expect_eq(m.used, sizeof *s);
    cr_expect_eq(s->count, 0);
    cr_expect_null(s->roots);
    cr_expect_eq(s->nlights, 0);
    cr_expect_not(s->has_camera);
    cr_expect_not(s->has_background);
    cr_expect_eq(s->primitives, 0);
    cr_expect_eq(s->arena.mem, &m);
    csg_scene_free(s);
    cr_expect_eq(m.used, 0);
    csg_scene_free(NULL);
}

Test(scene, scene_new_out_of_memory)
{
    CsgMem m = {.limit = 8};
    cr_expect_null(csg_scene_new(&m));
    cr_expect_eq(m.used, 0);
}

Test(scene, nodes_are_zeroed_and_count_primitives)
{
    CsgMem m = {0};
    CsgScene *s = csg_scene_new(&m);
    cr_assert_not_null(s);
    size_t solids = 0;
    for (int k = 0; k < CSG_KIND_COUNT; k++) {
        CsgNode *n = csg_node_new(s, (CsgKind)k);
        cr_assert_not_null(n);
        cr_expect_eq(n->kind, (CsgKind)k);
        cr_expect_eq(n->count, 0);
        cr_expect_null(n->children);
        cr_expect_eq(n->flags, 0);
        cr_expect_eq(n->line, 0);
        cr_expect(all_zero(&n->u, sizeof n->u), "payload of %s not zeroed",
                  csg_kind_name((CsgKind)k));
        if (k >= CSG_CUBE)
            solids++;
        cr_expect_eq(s->primitives, solids, "after a %s", csg_kind_name((CsgKind)k));
    }
    cr_expect_eq(solids, 9);
    cr_expect_gt(m.used, sizeof *s);
    csg_scene_free(s);
    cr_expect_eq(m.used, 0);
}

Test(scene, node_new_fails_under_the_limit)
{
    CsgMem m = {.limit = 4096};
    CsgScene *s = csg_scene_new(&m);
    cr_assert_not_null(s);
    cr_expect_null(csg_node_new(s, CSG_CUBE), "the first arena block does not fit");
    cr_expect_eq(s->primitives, 0, "a node that was not made is not counted");
    cr_expect_eq(m.used, sizeof *s);
    csg_scene_free(s);
    cr_expect_eq(m.used, 0);
}

/* The names of the OpenSCAD kinds are those `openscad -o x.csg` writes. */
Test(scene, kind_names)
{
    static const char *const want[CSG_KIND_COUNT] = {
        [CSG_GROUP] = "group", [CSG_UNION] = "union", [CSG_DIFFERENCE] = "difference",
        [CSG_INTERSECTION] = "intersection", [CSG_TRANSFORM] = "multmatrix",
        [CSG_MATERIAL] = "color", [CSG_RESIZE] = "resize", [CSG_CUBE] = "cube",
        [CSG_SPHERE] = "sphere", [CSG_CYLINDER] = "cylinder", [CSG_POLYHEDRON] = "polyhedron",
        [CSG_ELLIPSOID] = "ellipsoid", [CSG_PARABOLOID] = "paraboloid",
        [CSG_HYPERBOLOID] = "hyperboloid", [CSG_PLANE] = "plane", [CSG_QUADRIC] = "quadric",
    };
    for (int k = 0; k < CSG_KIND_COUNT; k++) {
        cr_assert_not_null(want[k], "kind %d has no expected name: update this test", k);
        cr_expect_str_eq(csg_kind_name((CsgKind)k), want[k]);
    }
    cr_expect_str_eq(csg_kind_name(CSG_KIND_COUNT), "?");
    cr_expect_str_eq(csg_kind_name((CsgKind)-1), "?");
}

Test(scene, kind_is_solid)
{
    const CsgKind ops[] = {CSG_GROUP, CSG_UNION, CSG_DIFFERENCE, CSG_INTERSECTION,
                           CSG_TRANSFORM, CSG_MATERIAL, CSG_RESIZE};
    const CsgKind solids[] = {CSG_CUBE, CSG_SPHERE, CSG_CYLINDER, CSG_POLYHEDRON,
                              CSG_ELLIPSOID, CSG_PARABOLOID, CSG_HYPERBOLOID, CSG_PLANE,
                              CSG_QUADRIC};
    for (size_t i = 0; i < sizeof ops / sizeof *ops; i++)
        cr_expect_not(csg_kind_is_solid(ops[i]), "%s", csg_kind_name(ops[i]));
    for (size_t i = 0; i < sizeof solids / sizeof *solids; i++)
        cr_expect(csg_kind_is_solid(solids[i]), "%s", csg_kind_name(solids[i]));
    cr_expect_not(csg_kind_is_solid(CSG_KIND_COUNT));
    cr_expect_not(csg_kind_is_solid((CsgKind)-1));
}

/* ---- Matrices ------------------------------------------------------------------------------ */

static CsgMat4 mat(const double v[16])
{
    CsgMat4 m;
    for (int i = 0; i < 16; i++)
        m.m[i / 4][i % 4] = v[i];
    return m;
}

static void expect_mat(const CsgMat4 *got, const double want[16])
{
    for (int i = 0; i < 16; i++)
        cr_expect_eq(got->m[i / 4][i % 4], want[i], "element [%d][%d]: %g, want %g", i / 4,
                     i % 4, got->m[i / 4][i % 4], want[i]);
}

Test(mat4, identity)
{
    CsgMat4 m;
    memset(&m, 0x7f, sizeof m);
    csg_mat4_identity(&m);
    const double id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    expect_mat(&m, id);
}

/* Small integers, so every product is exact in double; the expected products were computed
 * independently (a three-line Python matrix product). */
Test(mat4, product_is_row_by_column)
{
    const double av[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    const double bv[16] = {2, 0, 0, 1, 0, 3, 0, 2, 0, 0, 4, 3, 0, 0, 0, 1};
    CsgMat4 a = mat(av), b = mat(bv), r;
    csg_mat4_mul(&a, &b, &r);
    const double ab[16] = {2, 6, 12, 18, 10, 18, 28, 46, 18, 30, 44, 74, 26, 42, 60, 102};
    expect_mat(&r, ab);
    csg_mat4_mul(&b, &a, &r);
    const double ba[16] = {15, 18, 21, 24, 41, 46, 51, 56, 75, 82, 89, 96, 13, 14, 15, 16};
    expect_mat(&r, ba);
}

/* translate([1,2,3]) scale(2): p' = T S p, so the scale applies first. */
Test(mat4, transform_composition_applies_the_right_factor_first)
{
    const double tv[16] = {1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
    const double sv[16] = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
    CsgMat4 t = mat(tv), s = mat(sv), r;
    csg_mat4_mul(&t, &s, &r);
    const double ts[16] = {2, 0, 0, 1, 0, 2, 0, 2, 0, 0, 2, 3, 0, 0, 0, 1};
    expect_mat(&r, ts);
    csg_mat4_mul(&s, &t, &r);
    const double st[16] = {2, 0, 0, 2, 0, 2, 0, 4, 0, 0, 2, 6, 0, 0, 0, 1};
    expect_mat(&r, st);
}

Test(mat4, identity_is_neutral)
{
    const double av[16] = {1, -2, 3, 0.5, 4, 5, -6, 7, 0.25, 8, 9, 10, 0, 0, 0, 1};
    CsgMat4 a = mat(av), id, r;
    csg_mat4_identity(&id);
    csg_mat4_mul(&a, &id, &r);
    expect_mat(&r, av);
    csg_mat4_mul(&id, &a, &r);
    expect_mat(&r, av);
}

Test(mat4, output_may_alias_an_input)
{
    const double av[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    const double bv[16] = {2, 0, 0, 1, 0, 3, 0, 2, 0, 0, 4, 3, 0, 0, 0, 1};
    const double ab[16] = {2, 6, 12, 18, 10, 18, 28, 46, 18, 30, 44, 74, 26, 42, 60, 102};
    CsgMat4 a = mat(av), b = mat(bv);
    csg_mat4_mul(&a, &b, &a);
    expect_mat(&a, ab);
    a = mat(av);
    csg_mat4_mul(&a, &b, &b);
    expect_mat(&b, ab);
    /* squaring in place */
    CsgMat4 c = mat(bv);
    csg_mat4_mul(&c, &c, &c);
    const double bb[16] = {4, 0, 0, 3, 0, 9, 0, 8, 0, 0, 16, 15, 0, 0, 0, 1};
    expect_mat(&c, bb);
}
