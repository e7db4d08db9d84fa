/* lesson_open.h: a lesson by name, ready to fly: found (app/lesson/lesson_find.h), loaded and
 * applied to its scenario, and the pieces every command that flies a lesson shares (the power
 * recovery of the headless pilots).
 *
 * The command owns what it gets: the lesson and the scenario are plain data (allocate them:
 * 60 and 13 kB). The rows the grade takes are the session's every 10 ms
 * (app_telemetry_every(100.0, step)). Errors are bad input (exit status 2) in a file_error naming
 * the command line (an unknown lesson), the lesson file (an unknown scenario, a bad field) or the
 * scenario.
 */
#ifndef AUTOROT_APP_LESSON_OPEN_H
#define AUTOROT_APP_LESSON_OPEN_H

#include <stdbool.h>

#include "app/lesson/lesson.h"
#include "input/pilots.h"
#include "sim/files/scenario.h"

/* name: a lesson's name (scenarios/lessons/NAME.json under the data roots) or a lesson file.
 * Returns 0, or -1 with err. */
int lesson_open(const char *name, lesson *L, scenario *sc, file_error *err);

/* The headless pilots' power recovery for the lesson: false for a touchdown lesson. */
bool lesson_recovery_def(const lesson *L, pilot_recovery_def *out);

#endif
