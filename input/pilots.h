/* pilots.h: the non-human pilots for headless runs (the interface is sim/world/pilot.h).
 *
 * hold:        the controls frozen at the initial trim, whatever happens (the paper's
 *              frozen-control case of docs/model.md 16.5).
 * schedule:    piecewise-linear control histories against time since the failure, from the
 *              scenario; trim before the failure and where a history is empty.
 * flight-test: flies like the paper's test pilot (input/pilot_flight_test.c documents the
 *              rules): holds the controls for the delay, lowers the collective and governs
 *              rotor speed with it, holds the glide speed with the cyclic, and starts the
 *              collective flare early, at a fixed height.
 * optimal:     tracks the optimal landing (a trajectory from sim/optimal, the ghost) with
 *              feedback (input/pilot_optimal.c documents the law and its gains); the live
 *              one re-plans it from its own state as it flies (sim/optimal/planner.h).
 * recorded:    flies a recording again (input/recording.h, with the recorder).
 * recovery:    the power recovery of a practice autorotation around another pilot (which flies
 *              the autorotation): at a height after a simulated failure it opens the throttle
 *              and flies to a hover or a climb (input/pilot_recovery.c documents the law).
 * human:       the trainee in the window: flies the controls' positions
 *              (input/control_state.h), advancing its keys and rate axes one physics step at a
 *              time (the loop feeds the devices between frames), through the helicopter's
 *              rigging; no reaction delay is imposed (the trainee has their own).
 * Each create function fills a pilot whose self it allocates; pilot_destroy frees it.
 * Returns 0, or -1 with msg filled.
 */
#ifndef AUTOROT_PILOTS_H
#define AUTOROT_PILOTS_H

#include <stddef.h>

#include "input/control_state.h"
#include "sim/files/scenario.h"
#include "sim/model/model.h"
#include "sim/optimal/planner.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/pilot.h"

int pilot_hold_create(pilot *out, char *msg, size_t msg_size);
int pilot_schedule_create(pilot *out, const scenario_schedule *sch, char *msg, size_t msg_size);
int pilot_flight_test_create(pilot *out, const scenario_flight_test *ft, const model *m, char *msg,
                             size_t msg_size);
/* traj: the optimal landing, times since the failure (copied); height_at_failure_m: the wheel
 * height at the failure, which places it (h = height_at_failure_m - z). */
int pilot_optimal_create(pilot *out, const trajectory *traj, double height_at_failure_m,
                         const heli_params *heli, char *msg, size_t msg_size);
/* The live optimal pilot: the same law, flying traj until its own planner (made from live,
 * copied, owned by the pilot) shows a plan, then always the newest good plan, re-planned from
 * the helicopter's own state (sim/optimal/planner.h). For a headless run live->mode must be
 * PLANNER_DETERMINISTIC (re-plans at fixed flight-time instants, in the pilot's own call,
 * shown a fixed flight time later: the flight is the same bit for bit on any machine); the
 * process must run no other IPOPT solve while the pilot flies (one solve at a time). */
int pilot_optimal_live_create(pilot *out, const trajectory *traj, double height_at_failure_m,
                              const heli_params *heli, const planner_def *live, char *msg,
                              size_t msg_size);

/* The live pilot's planner for sc with aerodynamics aero: planner_def_from_scenario's problem
 * (the ghost's flyable one), PLANNER_DETERMINISTIC (re-plans every 0.1 s of flight time, each
 * shown 0.1 s after its state), and no re-plan with less than PILOT_OPTIMAL_TIME_TO_GO_MIN_S
 * left of the last plan (input/pilot_optimal.c says why). */
#define PILOT_OPTIMAL_TIME_TO_GO_MIN_S 1.5
void pilot_optimal_planner_def(planner_def *d, const scenario *sc, model_aero aero);

/* The live pilot's re-planning so far. */
typedef struct pilot_optimal_stats {
    int replans;             /* solves started (the planner's re-plan instants reached) */
    int plans;               /* good plans taken over */
    int failed;              /* failed or bad-state re-plans (the plan flown kept) */
    int too_short;           /* too-short re-plans (the last second: the plan flown kept) */
    double first_e_star;     /* the first good plan's E* (-1: none yet) */
    double last_e_star;      /* the newest good plan's E* (-1: none yet) */
    double last_plan_time_s; /* its state's time since the failure */
    int last_status;         /* the newest shown plan's replan_status */
} pilot_optimal_stats;

/* Fills out for an optimal pilot (zero counts for the open-loop one). Returns 0, or -1 if pl
 * is not an optimal pilot. */
int pilot_optimal_stats_get(const pilot *pl, pilot_optimal_stats *out);

/* The power recovery (input/pilot_recovery.c): inner (the caller's, it must outlive the pilot)
 * flies until the wheels come down to throttle_height_m after a simulated failure (or until
 * throttle_after_s after it); then the
 * throttle opens and the pilot flies to a hover at hover_height_m, or climbs away. m is the
 * run's model (the hold's trim is solved with it). */
typedef enum pilot_recovery_kind {
    PILOT_RECOVERY_HOVER = 0, /* to a hover: the end of a straight-in with power recovery */
    PILOT_RECOVERY_CLIMB,     /* climbing away: a power recovery at a safe height */
} pilot_recovery_kind;

typedef struct pilot_recovery_def {
    pilot_recovery_kind kind;
    double throttle_height_m; /* the cue: the throttle opens at or below this wheel height, */
    double throttle_after_s;  /* or this long after the failure (negative: by height only) */
    double hover_height_m;    /* the hover's wheel height */
} pilot_recovery_def;

int pilot_recovery_create(pilot *out, pilot *inner, const pilot_recovery_def *def, const model *m,
                          char *msg, size_t msg_size);

/* ic: the window's controls (the caller's; it must outlive the pilot). */
int pilot_human_create(pilot *out, input_controls *ic, char *msg, size_t msg_size);

#endif
