/* lesson_grade.h: a flight graded against its lesson, and the lesson's live callouts.
 *
 * The two functions the window calls (docs/lessons.md, "In the window"):
 *
 *   At the end of a flight:
 *     json_t *g = lesson_grade(L, &sc->heli, rows, n_rows, session_get_summary(s), status,
 *                              &optimum_or_NULL, msg, sizeof msg);
 *     char *text = lesson_grade_dumps(g);   the bytes `autorot grade` gives for the recording
 *   Every telemetry row as it comes (the HUD's callouts, with a sound cue for warnings):
 *     lesson_monitor *mon = lesson_monitor_create(L, &sc->heli);
 *     int n = lesson_monitor_row(mon, row, events, LESSON_EVENTS_MAX);
 *     lesson_monitor_destroy(mon);
 *
 * The grade: each standard's measure (app/debrief/measures.h) in its phase against its
 * tolerance, each gate's conditions where the flight crossed it (and whether a pilot outside
 * them went around), and the flight's ending against the lesson's. Each element gets a mark on
 * Transport Canada's 4-point scale (TP 3077: 4 well executed, 3 minor errors, 2 major errors,
 * 1 critical errors or aim not achieved); the lesson's grade is the weakest element's, as TP 3077
 * sets an exercise's. A standard met is 4, or 3 when its series strayed outside its band for
 * less than its allowance; a gate met is 4, or 3 after a go-around; missed is 2, or 1 for a
 * critical standard, a crash or a flight that ended in neither a touchdown nor a recovery.
 * passed: every element met (grade 3 or 4). tips: at most three, the missed elements' own (the
 * common errors of the FAA Helicopter Flying Handbook, FAA-H-8083-21B ch. 11, in the lesson's
 * words), critical ones first. A series standard is missed when one excursion outlasts its
 * allowance ("failing to take prompt corrective action", FAA-S-8081-3B) or all of them together
 * last more than the allowance and MEASURE_CONSISTENT_FRACTION of the phase ("consistently
 * exceeding").
 *
 * Pure: the result depends on the lesson, the parameters, the rows (every 10 ms, the session's
 * default telemetry rate: the window must keep them at that rate), the summary and the optimum
 * only: no SDL, no files, no clock. Numbers in the JSON are rounded (LESSON_GRADE_DIGITS) so
 * that the text is the same whatever the printer's precision.
 */
#ifndef AUTOROT_APP_LESSON_GRADE_H
#define AUTOROT_APP_LESSON_GRADE_H

#include <jansson.h>
#include <stdbool.h>
#include <stddef.h>

#include "app/lesson/lesson.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/session.h"

#define LESSON_GRADE_SCALE                                                                         \
    "Transport Canada's 4-point scale (TP 3077): 4 well executed, 3 minor errors, 2 major "        \
    "errors, 1 critical errors or aim not achieved; the lesson's grade is its weakest element's"
/* Decimals kept of every number in the grade's unit. */
#define LESSON_GRADE_DIGITS 3
#define LESSON_TIPS_MAX     3

/* The optimal landing from the flight's failure, for the standards that compare with it. */
typedef struct lesson_optimum {
    const trajectory *traj;
    double height_at_failure_m;
} lesson_optimum;

/* The grade (a new JSON object; see above and docs/lessons.md "The grade"), or NULL with msg
 * (no telemetry after a failure, out of memory). p: the flight's helicopter (its scenario's,
 * with the lesson applied); optimum NULL: the standards that need it are not graded. */
json_t *lesson_grade(const lesson *L, const heli_params *p, const telemetry_row *rows, int n_rows,
                     const session_summary *sum, session_status status,
                     const lesson_optimum *optimum, char *msg, size_t msg_size);

/* The grade's text: compact, keys in order, 10 significant digits (malloc'd; NULL: no memory). */
char *lesson_grade_dumps(const json_t *grade);

/* Whether a standard of L compares with the optimal landing (a *_vs_optimal measure): the
 * grade then needs the optimum, solved as `autorot grade` solves it. */
bool lesson_needs_optimum(const lesson *L);
/* A tolerance in the measure m's unit as the grade words it: "40 to 60 kt", "at most 1.5 s". */
void lesson_tolerance_text(const lesson_tolerance *t, measure_id m, char *out, size_t size);

/* ---- Live callouts ------------------------------------------------------------------------- */

typedef enum lesson_event_kind {
    LESSON_EVENT_GATE_INSIDE = 0, /* a gate reached inside its conditions: continue */
    LESSON_EVENT_GATE_OUTSIDE,    /* ... outside them: go around */
    LESSON_EVENT_EXCEEDANCE,      /* a series standard's value left its band */
    LESSON_EVENT_SUSTAINED,       /* ... and stayed out longer than its allowance */
    LESSON_EVENT_BACK,            /* ... and came back */
    LESSON_EVENT_ENTER,           /* no entry yet past the entry standard's tolerance */
    LESSON_EVENT_RECOVER,         /* the instructor's call: the power recovery now */
} lesson_event_kind;

typedef enum lesson_event_level {
    LESSON_LEVEL_INFO = 0,
    LESSON_LEVEL_CAUTION,
    LESSON_LEVEL_WARNING, /* with a sound cue in the window */
} lesson_event_level;

#define LESSON_EVENTS_MAX 8
#define LESSON_EVENT_TEXT 96

typedef struct lesson_event {
    lesson_event_kind kind;
    lesson_event_level level;
    double t_s;                   /* since the failure */
    int index;                    /* the standard's or gate's, -1 for none */
    char text[LESSON_EVENT_TEXT]; /* the callout, upper case: "300 FT GATE: GO AROUND" */
} lesson_event;

typedef struct lesson_monitor lesson_monitor;

/* Returns NULL (out of memory). The lesson and parameters are copied. */
lesson_monitor *lesson_monitor_create(const lesson *L, const heli_params *p);
void lesson_monitor_destroy(lesson_monitor *m);
/* The events of this row (the rows in time order, at any rate): how many were written. The
 * monitor's phases are its own, found as the flight goes (the entry as the grade's; the glide
 * until the pitch or the collective has risen into a flare by the flare detector's thresholds),
 * so a callout can come a little before or after the graded phase's edge. */
int lesson_monitor_row(lesson_monitor *m, const telemetry_row *row, lesson_event *out, int max);

#endif
