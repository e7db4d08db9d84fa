/* replay_flight.h: a headless replay's flight, flown first and then turned into frames.
 *
 * replay_fly() flies the whole session on the fixed physics step (exactly as `autorot sim`
 * does: the same pilot inputs give the same telemetry, bit for bit) and keeps one sample per
 * frame time in a flight view (app/view/flight_view.h): the state after the physics step nearest
 * each multiple of 1/fps of world time (sample j shows step max(1, round(j / (fps * step)))).
 * Rendering never touches the physics: a frame is drawn afterwards from its sample, so the
 * frame rate, size and camera cannot change the flight. Sampling rather than interpolating
 * keeps every number on a frame equal to the telemetry row of the step shown.
 *
 * Units SI and radians. A replay_flight owns its view and rows (replay_flight_free); the
 * scenario, pilot and trajectory of the definition stay the caller's and must outlive the
 * flight (its view points to the scenario and the ghost). Nothing prints.
 */
#ifndef AUTOROT_APP_REPLAY_FLIGHT_H
#define AUTOROT_APP_REPLAY_FLIGHT_H

#include <stdbool.h>
#include <stddef.h>

#include "app/view/flight_view.h"
#include "app/view/live_ghost.h"
#include "sim/world/session.h"

typedef struct replay_def {
    /* The run: scenario, aerodynamics, pilot, telemetry rows (every N steps, on_row may be
     * NULL) and a recording's manual failure, as a session takes them. */
    session_def session;
    double fps; /* samples per second of world time, 1 to 240 */
    /* The ghost: the optimal landing (times since the failure), or NULL for none. */
    const trajectory *ghost;
    double ghost_height_at_failure_m; /* its wheel height at t = 0 (h = this - z) */
    bool keep_rows;                   /* also keep the telemetry rows (for the debrief) */
    /* The live ghost (--live-ghost; NULL: none): fed after every step and shown in place of
     * the fixed ghost (PLANNER_DETERMINISTIC, so that the frames are the same on any machine).
     * The caller's; for the gauge's telemetry columns, session.on_row = live_ghost_row. */
    live_ghost *live;
} replay_def;

/* session_def_default's run, 30 samples a second, no ghost. */
void replay_def_default(replay_def *d);

typedef struct replay_flight {
    double fps;
    flight_view *view;
    int n;                        /* samples, as the view has them */
    const flight_sample *samples; /* the view's, valid until replay_flight_free */
    bool has_ghost;               /* a fixed or a live ghost */
    double ghost_touchdown_x_m;   /* where the ghost lands (the touchdown zone's centre) */
    double ghost_end_s;           /* the ghost's touchdown, s since the failure */
    session_status status;        /* SESSION_DONE, or SESSION_ERROR (summary.message says) */
    session_summary summary;
    telemetry_rows rows; /* keep_rows: the telemetry rows */
} replay_flight;

/* Flies the run. Returns 0 (the flight may still have ended in SESSION_ERROR: look at status),
 * or -1 with msg when it cannot be flown at all (no trim, out of memory). */
int replay_fly(const replay_def *d, replay_flight *out, char *msg, size_t msg_size);
void replay_flight_free(replay_flight *f);

/* The samples whose time since the failure lies in [from_s, to_s] (1 ms of slack): the first
 * index and the count (0 if none). */
void replay_frame_range(const replay_flight *f, double from_s, double to_s, int *first, int *count);

/* Fills out for sample k (flight_view_frame). */
void replay_frame(const replay_flight *f, int k, const flight_view_opts *o, render_frame *out);

#endif
