/* scene_fixture.h - the unit tests' common fixture: a fresh scene for each test, on a memory
 * counter of its own that must be back at zero afterwards (everything allocated returned).
 * Included by a test file after criterion.h and csg.h, then
 *     TestSuite(name, .init = scene_setup, .fini = scene_teardown);  */
#ifndef QCSG_SCENE_FIXTURE_H
#define QCSG_SCENE_FIXTURE_H

#include <string.h>

static CsgScene *scene;
static CsgMem mem;

static void scene_setup(void)
{
    memset(&mem, 0, sizeof mem);
    scene = csg_scene_new(&mem);
}

static void scene_teardown(void)
{
    csg_scene_free(scene);
    cr_assert_eq(mem.used, 0, "memory all returned (%zu bytes left)", mem.used);
}

#endif
