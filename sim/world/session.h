/* session.h: one run of a scenario, from the powered trim through the failure to a graded
 * touchdown, on the fixed step.
 *
 * The session trims the helicopter at the scenario's initial condition, builds the world,
 * asks the pilot for controls every step, fails the engine when the scenario says, detects
 * the first gear contact and grades it, keeps flying for a settling time after it (the ground
 * run, in which skids can still crash: touchdown.h), and hands each telemetry row to a
 * callback. Interactive and headless runs both drive it through session_step, so the same
 * scenario and pilot inputs give the same telemetry bit for bit.
 * A gear contact before the power failure is no power-failure landing: the run stops there
 * with SESSION_ERROR and no verdict (verdict NONE, the message says when).
 * A flight whose engine drives the rotor again after a simulated failure (the power recovery:
 * the needles joined, the rotor at or above the low-rotor warning's speed) ends when it has
 * held SESSION_RECOVERY_HOLD_S of steady powered flight: a hover (speed within
 * SESSION_HOVER_SPEED_MPS, rate of descent or climb within SESSION_RECOVERY_SINK_MPS) or a
 * climb-out (climbing faster than SESSION_RECOVERY_SINK_MPS). docs/lessons.md says why these
 * values. No touchdown is graded then (verdict NONE).
 * The session owns its world; the scenario and the pilot stay the caller's.
 */
#ifndef AUTOROT_SESSION_H
#define AUTOROT_SESSION_H

#include <stdbool.h>
#include <stdint.h>

#include "sim/files/scenario.h"
#include "sim/files/telemetry.h"
#include "sim/model/trim.h"
#include "sim/world/pilot.h"
#include "sim/world/touchdown.h"
#include "sim/world/world.h"

typedef struct session session;

/* The power recovery's end (above; docs/lessons.md, "A steady hover"). */
#define SESSION_RECOVERY_HOLD_S   3.0
#define SESSION_RECOVERY_SINK_MPS 0.3048  /* 1 ft/s */
#define SESSION_HOVER_SPEED_MPS   2.57222 /* 5 kt */

/* What fails the engine. */
typedef enum session_failure_source {
    SESSION_FAILURE_SCENARIO = 0, /* the scenario's trigger: a time, a height, or (manual) a call
                                     to session_trigger_failure() */
    SESSION_FAILURE_EXTERNAL,     /* only session_trigger_failure() or failure_at_step: the
                                     window's failure key or random time, or a recording of
                                     one of those replayed */
} session_failure_source;

typedef struct session_def {
    const scenario *sc;
    model_opts opts; /* aerodynamics and switches; the dynamics are always rigid */
    pilot *pilot;
    int telemetry_every; /* a row every N steps (1: every step); 0: no rows */
    void (*on_row)(void *ctx, const telemetry_row *row);
    void *row_ctx;
    double settle_s; /* flight after the touchdown, for the roll-out (default 3 s) */
    /* A manual failure at a known step (a recording replays the one it holds): when set, the
     * engine fails at the start of step failure_at_step (counted from 0, that is after that
     * many steps), exactly as session_trigger_failure() called before that session_step. */
    bool failure_at_step_set;
    long failure_at_step;
    session_failure_source failure_source; /* default SCENARIO */
    /* Stop after this many steps (0: no limit): a partial recording replays what it holds. The
     * run then ends DONE without a touchdown unless it had one, and the message says why. */
    long max_steps;
    /* Optional: when the scenario itself cannot be flown from its start (no powered trim at
     * its speed inside the helicopter's rigging and power, or the wheels on the ground at the
     * trim attitude), session_create fills this with the scenario file, line, field, value and
     * the range that can (bad input: exit status 2) besides its message. */
    file_error *bad_input;
} session_def;

void session_def_default(session_def *def);

typedef enum session_status {
    SESSION_RUNNING = 0,
    SESSION_DONE,  /* touchdown and settling done, time limit, or stopped out of envelope */
    SESSION_ERROR, /* non-finite state, model or ODE failure, pilot failure */
} session_status;

typedef struct session_summary {
    trim_result trim;           /* the initial powered trim */
    touchdown_result touchdown; /* verdict NONE if the run ended without touchdown */
    bool out_of_envelope;       /* the run stopped because the state left the envelope */
    char message[256];          /* why the run stopped early, if it did */
    double end_time_s;
    double failure_time_s;                   /* world time of the failure (negative: none) */
    double failure_distance_m;               /* distance flown when the engine failed */
    double rotor_min_ratio, rotor_max_ratio; /* Omega/Omega_0 after the failure */
    double rotor_low_s, rotor_high_s;        /* time spent outside the rotor limits */
    double max_load_factor;                  /* in flight, before touchdown */
    double max_descent_rate_mps;             /* in flight */
    /* The power recovery (above): the engine joined again, and the steady flight that ended
     * the run. */
    double engine_rejoined_time_s; /* world time the needles first joined after a simulated
                                      failure (negative: never) */
    bool power_recovered;          /* the run ended in steady powered flight */
    bool recovery_hover;           /* ... a steady hover (else a climb-out) */
    double recovery_start_s;       /* world time the steady hover or climb began */
    double recovery_height_m;      /* the wheel height there */
    double ground_run_m;           /* distance from the first gear contact to the end of the run */
    long steps;
    uint64_t telemetry_hash; /* over every step's row, recorded or not */
} session_summary;

/* Returns NULL with a message if the scenario cannot be trimmed or flown (and def->bad_input
 * filled when that is the scenario's fault, see above). */
session *session_create(const session_def *def, char *err, size_t err_size);
void session_destroy(session *s);

session_status session_step(session *s);
session_status session_run(session *s); /* steps until DONE or ERROR */

/* Manual failure trigger (a key in the window, an instructor's button). */
void session_trigger_failure(session *s);

const session_summary *session_get_summary(const session *s);
const world_snapshot *session_snapshot(const session *s);
const model *session_model(const session *s);
/* The row of the last step (what the HUD shows). */
const telemetry_row *session_last_row(const session *s);

#endif
