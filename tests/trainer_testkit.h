/* trainer_testkit.h: the light trainer's helicopter file (scenarios/helicopters/r22.json) for
 * the tests that fly, draw or hear it, loaded with a failed check (not an abort) when it cannot
 * be. Include after testkit.h; link autorot_files. Tests run from the source tree's root. */
#ifndef AUTOROT_TRAINER_TESTKIT_H
#define AUTOROT_TRAINER_TESTKIT_H

#include "sim/files/heli_file.h"

#define TK_R22_PATH "scenarios/helicopters/r22.json"

static inline heli_params tk_r22(void)
{
    heli_params h;
    file_error e;
    char buf[1024];
    const int rc = heli_file_load(TK_R22_PATH, &h, &e);
    CHECK_MSG(rc == 0, "%s", file_error_format(&e, buf, sizeof buf));
    if (rc) heli_params_s58(&h);
    return h;
}

#endif
