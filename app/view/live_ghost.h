/* live_ghost.h: the live ghost of a flight (issue 12): the planner (sim/optimal/planner.h) fed
 * with the helicopter's state after every physics step, the plan a frame or a telemetry row
 * shows, the gauge it gives, and what the flight's summary and debrief say of it.
 *
 * One flight at a time (live_ghost_reset for the next). The caller steps its session and calls
 * live_ghost_after_step after each step: after the failure and before the touchdown, that
 * records the helicopter's distance, height, speed and controls (the ghost is placed at the
 * helicopter's distance at its plan's state time; the lost moment is reported with the state
 * then) and posts the state to the planner. PLANNER_DETERMINISTIC (headless replay and sim,
 * the window's --clock steps) solves in that call at every 0.1 s of flight time and shows each
 * plan 0.1 s later, so that the same flight gives the same plans, gauge, frames and telemetry
 * on any machine; PLANNER_ASYNC (the window) posts to the planner's thread at the same
 * instants (a state every 0.1 s of flight, not every step: the solver thread idles between
 * solves), refreshes the posted state at every step while the solver is still busy with an
 * earlier one (so that it plans from the newest state when it is free), and never waits.
 *
 * live_ghost_latest is the way to the plan a frame or a row shows: the planner's newest at a
 * time since the failure; it changes no statistics. live_ghost_after_step counts each new plan
 * once as the flight reaches it (its status, E*, iterations), so that the summary depends on
 * the flight alone, not on how often frames or rows look. The E*(t) it keeps is each solved
 * plan's E* at its state's time; the safe landing is lost at the first of them above 1 (the
 * state then from the record above), or never. Where the gauge is unknown (a failed plan, a
 * state that cannot be planned, a plan too old) is kept as spans of time since the failure:
 * the words never say that a safe landing existed throughout unless every re-plan was solved
 * and the gauge was known from the first plan to the end.
 *
 * The gauge's problem is the planner's (replan_def_from_scenario) on LIVE_GHOST_INTERVALS
 * intervals with the gauge's acceptable stop for warm re-plans (replan_def_gauge), in both modes,
 * so that the window and a headless replay give the same E* for the same state: 60 rather than the
 * optimal pilot's 100, E* within 1 % of it and each iteration about 40 % cheaper, which the
 * window's frames feel on two cores with llvmpipe (before the scene got cheaper, 1.15-1.21x the
 * frame time p99 without the planner on 60 against 1.28x on 100: docs/model-notes.md; bench/planner
 * measures both meshes).
 *
 * Units SI and radians; times are seconds since the failure. The live ghost owns its planner
 * and records; the scenario must outlive it. Used from the flight loop's thread only.
 */
#ifndef AUTOROT_APP_LIVE_GHOST_H
#define AUTOROT_APP_LIVE_GHOST_H

#include <stdbool.h>
#include <stddef.h>

#include <jansson.h>

#include "render/render.h"
#include "sim/files/scenario.h"
#include "sim/files/telemetry.h"
#include "sim/optimal/planner.h"
#include "sim/world/session.h"

typedef struct live_ghost live_ghost;

#define LIVE_GHOST_INTERVALS 60
#define LIVE_GHOST_SPANS_MAX 16 /* unknown spans kept (all are counted) */

/* The helicopter at a time after the failure, as the record keeps it. */
typedef struct live_ghost_point {
    double t_s, x_m, height_m, u_mps, collective_rad, cyclic_rad;
} live_ghost_point;

/* What the flight's summary says of the live ghost. */
typedef struct live_ghost_stats {
    int plans;                            /* plans shown (each new one seen by live_ghost_latest) */
    int ok, too_short, failed, bad_state; /* their statuses */
    int lost_certified; /* REPLAN_LOST: no safe landing by the height-rate bound, unsolved */
    int kept;           /* REPLAN_KEPT: no safe landing still, the last plan kept */
    int iterations_total, iterations_max;
    double unknown_s;  /* flight time after the failure, before the touchdown, gauge unknown */
    int unknown_spans; /* spans of it, from the first plan on (one that starts there counts) */
    /* The first LIVE_GHOST_SPANS_MAX of them: from the first unknown step to the last (s since
     * the failure). */
    int n_unknown;
    double unknown_from_s[LIVE_GHOST_SPANS_MAX], unknown_to_s[LIVE_GHOST_SPANS_MAX];
    double end_s;        /* the last step recorded (the touchdown or the flight's end), NaN none */
    double e_star_first; /* the first solved plan's (NaN: none) */
    double e_star_first_time_s;   /* its state's time */
    double e_star_at_first_input; /* the first solved plan from the end of the pilot's delay on */
    double e_star_first_input_time_s;
    double e_star_min, e_star_max; /* over the solved plans (NaN: none) */
    double e_star_last;            /* the last solved plan's */
    bool lost;                     /* the safe landing was lost (E* > 1, or a REPLAN_LOST) */
    bool lost_at_first_plan;       /* already at the first plan: none from the failure on */
    live_ghost_point lost_at;      /* the helicopter then (lost) */
    double lost_e_star;            /* the E* then */
} live_ghost_stats;

/* sc's planner (planner_def_from_scenario) in mode. Returns NULL with err. */
live_ghost *live_ghost_create(const scenario *sc, planner_mode mode, char *err, size_t err_size);
void live_ghost_destroy(live_ghost *g);
/* A new flight: no plans, no records. */
void live_ghost_reset(live_ghost *g);

/* After each session_step of s: records and posts the state (after the failure, before the
 * touchdown), and counts the gauge's unknown time. Returns 0, or -1 when out of memory. */
int live_ghost_after_step(live_ghost *g, const session *s);

/* The plan shown at t_since_failure_s (planner_latest; never NULL). Changes no statistics.
 * Valid until the next live_ghost_latest, live_ghost_after_step, reset or destroy. */
const planner_plan *live_ghost_latest(live_ghost *g, double t_since_failure_s);

/* The helicopter's distance at a time after the failure (the record's nearest step at or
 * before it; the first record's before it). NaN before any record. */
double live_ghost_x_at(const live_ghost *g, double t_since_failure_s);

/* The gauge a plan shows (flight_view_gauge_from_plan's rules) as telemetry columns. */
void live_ghost_telemetry_gauge(const planner_plan *pl, bool engine_failed, telemetry_gauge *out);

/* A telemetry row sink with the gauge: ctx is the live_ghost, which writes the row with the
 * gauge at its time into the sink set here (NULL: none). */
void live_ghost_set_sink(live_ghost *g, telemetry_file *sink);
void live_ghost_row(void *ctx, const telemetry_row *r);

const live_ghost_stats *live_ghost_get_stats(const live_ghost *g);
/* E*(t): each solved plan's E* (e_star) at its state's time (t_s), in time order; returns how
 * many (REPLAN_LOST's lower bounds are not in it). Valid until the next live_ghost_latest,
 * reset or destroy. */
int live_ghost_e_series(const live_ghost *g, const double **t_s, const double **e_star);
/* The debrief's words for the loss: "safe landing lost 6.6 s after the failure, at 45 ft and
 * 66 kt (collective 3.0 deg, cyclic 1.0 deg)" (with "by" and the unknown span when the gauge was
 * unknown before it: it may have been lost then), "no safe landing from the failure on (E*
 * 1.31)", "a safe landing existed throughout (E* at most 0.65)" only when every plan was solved
 * and the gauge never unknown, else what was known and the unknown span ("... but the gauge
 * was unknown for 2.57 s, from 5.4 s to the end of the flight at 7.9 s after the failure (27 of
 * 59 plans failed)"); "" when nothing was planned. */
void live_ghost_lost_words(const live_ghost_stats *st, char *out, size_t out_size);

/* The summary's keys (docs/formats.md: "live_ghost_*", "e_star_*", "safe_landing_*") into o, an
 * object the caller owns: the statistics above (the unknown spans as [from, to] pairs,
 * "live_ghost_unknown_spans_s") and the safe landing's loss, an object with the time since the
 * failure, height, speed and controls then (feet, knots, degrees and the lever's and stick's
 * positions beside the SI values), or null when it never was lost. */
void live_ghost_summary_add(const live_ghost *g, json_t *o);
/* The "safe_landing_lost" value alone (a new reference: an object or null). */
json_t *live_ghost_lost_json(const live_ghost_stats *st, const heli_params *heli);

#endif
