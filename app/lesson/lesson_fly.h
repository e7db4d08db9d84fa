/* lesson_fly.h: a flight of a lesson flown headless and graded, the one way there is: `autorot
 * grade` flies its pilots through it, and the window's finish flies the trainee's own recording
 * through it, so that the window's grade and `autorot grade --pilot recorded:THAT.csv` are the
 * same bytes by construction.
 *
 * The flight: ap's pilot (created; the optimal one needs the optimum) in the lesson's scenario
 * (lesson_apply'd), around the lesson's power recovery for a headless pilot (a recording holds
 * its own throttle), its telemetry kept every 10 ms (the grade's rate); then lesson_grade with
 * the optimum when there is one. Nothing prints: a background job may call it (with ODE set up
 * on its thread, world_thread_init). The caller owns the lesson_flight (lesson_flight_free).
 */
#ifndef AUTOROT_APP_LESSON_FLY_H
#define AUTOROT_APP_LESSON_FLY_H

#include <jansson.h>
#include <stddef.h>

#include "app/lesson/lesson.h"
#include "app/run/app_pilot.h"
#include "input/recording.h"
#include "sim/files/telemetry.h"
#include "sim/world/session.h"

typedef struct lesson_flight {
    telemetry_rows kept;
    session_status status;
    session_summary summary;
    json_t *grade; /* lesson_grade's object (owned) */
} lesson_flight;

/* Flies and grades (out zeroed here). opt NULL or not usable: the standards against the
 * optimum are not graded. rec (NULL: none): an open recording the flight's controls go to, as
 * the session applies them (the caller commits it). Returns 0; 2 with ferr (bad input: a
 * recording too short for the flight); 1 with msg (cannot fly, no telemetry after the failure,
 * out of memory). The run's own message (a time limit reached) is in out->summary.message. */
int lesson_fly(const lesson *L, const scenario *sc, const model *m, app_pilot *ap,
               const app_optimal *opt, recording_writer *rec, lesson_flight *out, file_error *ferr,
               char *msg, size_t msg_size);
void lesson_flight_free(lesson_flight *f);

/* The recording at path, a flight of L (sc: its scenario with the lesson applied) with
 * aerodynamics aero, flown again and graded as `autorot grade L --pilot recorded:PATH` grades
 * it (opt: the optimum that command would have, or NULL). *grade is new (the caller's).
 * Returns 0; 2 with ferr (a recording that is not this lesson's, or cut short); 1 with msg. */
int lesson_grade_recording(const lesson *L, const scenario *sc, model_aero aero, const char *path,
                           const app_optimal *opt, json_t **grade, file_error *ferr, char *msg,
                           size_t msg_size);

#endif
