/* lesson_open.c: a lesson by name, ready to fly (see lesson_open.h). */
#include "app/lesson/lesson_open.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "app/lesson/lesson_find.h"

int lesson_open(const char *name, lesson *L, scenario *sc, file_error *err)
{
    char path[SCENARIO_PATH_MAX], spath[SCENARIO_PATH_MAX];
    file_error_clear(err);
    if (lesson_find_lesson(name, path, sizeof path, err) || lesson_load(path, L, err) ||
        lesson_find_scenario(L->scenario, path, L->scenario_line, spath, sizeof spath, err) ||
        scenario_load(spath, sc, err))
        return -1;
    return lesson_apply(L, sc, err);
}

bool lesson_recovery_def(const lesson *L, pilot_recovery_def *out)
{
    if (L->ending == LESSON_END_TOUCHDOWN || !L->has_recovery) return false;
    memset(out, 0, sizeof *out);
    out->kind = L->ending == LESSON_END_HOVER ? PILOT_RECOVERY_HOVER : PILOT_RECOVERY_CLIMB;
    out->throttle_height_m = L->recovery.by_height ? L->recovery.height_m : -HUGE_VAL;
    out->throttle_after_s = L->recovery.by_height ? -1.0 : L->recovery.after_s;
    out->hover_height_m = L->recovery.hover_height_m;
    return true;
}
