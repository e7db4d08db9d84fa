/* replay_flight.h: a headless replay's flight, flown first and then turned into frames.
 *
 * replay_fly() flies the whole session on the fixed physics step (exactly as `autorot sim`
 * does: the same pilot inputs give the same telemetry, bit for bit) and keeps one sample per
 * frame time: the state after the physics step nearest each multiple of 1/fps of world time
 * (sample j shows step max(1, round(j / (fps * step)))). Rendering never touches the physics:
 * a frame is drawn afterwards from its sample, so the frame rate, size and camera cannot
 * change the flight. Sampling rather than interpolating keeps every number on a frame equal
 * to the telemetry row of the step shown.
 *
 * Each sample holds that step's telemetry row (the HUD's values come from it, through
 * replay_hud_from_row(), the one place that maps a row to the HUD), the helicopter's pose,
 * the warnings, the verdict once touched down, and the ghost: the optimal landing at the same
 * time since the failure (the row's time_since_failure_s). Before the failure the ghost flies
 * with the helicopter; from the failure it is placed at the helicopter's distance at the
 * failure and at the optimal problem's failure height; after its own touchdown it stays
 * landed where it touched. Trails and the H-V track are the samples up to the frame.
 *
 * Warnings: LOW ROTOR RPM below the helicopter's rotor_speed_min_ratio, VORTEX RING STATE
 * inside sim/model/vortex_ring.h's region at the step's rotor state; both only in flight
 * (before the first gear contact).
 *
 * Units SI and radians. A replay_flight owns its arrays (replay_flight_free); the scenario,
 * pilot and trajectory of the definition stay the caller's and are not kept. Nothing prints.
 */
#ifndef AUTOROT_REPLAY_FLIGHT_H
#define AUTOROT_REPLAY_FLIGHT_H

#include <stdbool.h>
#include <stddef.h>

#include "render/render.h"
#include "sim/files/scenario.h"
#include "sim/files/telemetry.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/session.h"

/* The tail rotor's turns per main-rotor turn, for the picture only (the model has no tail
 * rotor; the S-58's is about 4.6, as render/synthetic.c uses). */
#define REPLAY_TAIL_ROTOR_RATIO 4.6

typedef struct replay_def {
    const scenario *sc;
    model_opts opts; /* aerodynamics (the dynamics are rigid) */
    pilot *pilot;
    double fps; /* samples per second of world time, 1 to 240 */
    /* The ghost: the optimal landing (times since the failure), or NULL for none. */
    const trajectory *ghost;
    double ghost_height_at_failure_m; /* its wheel height at t = 0 (h = this - z) */
    /* Telemetry rows, as session_def's (every N steps; on_row may be NULL). */
    int telemetry_every;
    void (*on_row)(void *ctx, const telemetry_row *row);
    void *row_ctx;
    bool keep_rows; /* also keep those rows in the flight (for the debrief) */
    /* A recording's manual failure (session_def's). */
    bool failure_at_step_set;
    long failure_at_step;
} replay_def;

void replay_def_default(replay_def *d);

typedef struct replay_sample {
    long step;         /* physics steps flown when it was taken */
    telemetry_row row; /* that step's telemetry row */
    render_pose pose;  /* the helicopter */
    bool low_rotor_rpm, vortex_ring;
    bool on_ground; /* touched down at or before this step */
    render_verdict verdict;
    char verdict_reason[RENDER_REASON_MAX];
    render_pose ghost_pose;
    double ghost_collective, ghost_cyclic; /* the ghost's lever and stick, as render_hud's */
} replay_sample;

typedef struct replay_flight {
    double fps;
    heli_params heli;
    int n; /* samples */
    replay_sample *samples;
    render_point *trail, *ghost_trail; /* c.g. positions, one per sample */
    render_hv_point *track;            /* (u, h), one per sample */
    bool has_ghost;
    double ghost_touchdown_x_m; /* where the ghost lands (the touchdown zone's centre) */
    double ghost_end_s;         /* the ghost's touchdown, s since the failure */
    session_status status;      /* SESSION_DONE, or SESSION_ERROR (summary.message says) */
    session_summary summary;
    telemetry_row *rows; /* keep_rows: the telemetry rows */
    int n_rows;
} replay_flight;

/* Flies the run. Returns 0 (the flight may still have ended in SESSION_ERROR: look at status),
 * or -1 with msg when it cannot be flown at all (no trim, out of memory). */
int replay_fly(const replay_def *d, replay_flight *out, char *msg, size_t msg_size);
void replay_flight_free(replay_flight *f);

/* The samples whose time since the failure lies in [from_s, to_s] (1 ms of slack): the first
 * index and the count (0 if none). */
void replay_frame_range(const replay_flight *f, double from_s, double to_s, int *first, int *count);

/* What a frame shows besides the flight. */
typedef struct replay_view {
    bool ghost;                         /* draw the ghost (when the flight has one) */
    const render_hv_point *hv_boundary; /* the H-V unsafe region, or NULL */
    int hv_boundary_count;
} replay_view;

/* Fills out for sample k; out points into f (trails, track) and v (boundary). */
void replay_frame(const replay_flight *f, int k, const replay_view *v, render_frame *out);

/* The HUD's flight values from a telemetry row of helicopter p: rotor ratio, airspeed (the
 * forward speed u: no wind), height, rate of descent, pitch, and the lever and stick
 * positions (collective 0..1 over the rigging, cyclic -1 full forward .. +1 full aft). */
void replay_hud_from_row(const telemetry_row *r, const heli_params *p, render_hud *h);

/* Normalised lever and stick positions of blade angles (as replay_hud_from_row). */
double replay_collective_position(const heli_params *p, double collective_rad);
double replay_cyclic_position(const heli_params *p, double cyclic_rad);

#endif
