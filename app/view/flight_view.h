/* flight_view.h: what a frame shows of a flight, the one place that turns a session's state into
 * a render_frame, for the headless replay and the window alike (so that they cannot drift).
 *
 * A flight view collects samples of a running session (flight_view_capture, after a physics
 * step): the step's telemetry row (the HUD's numbers come from it, through
 * flight_view_hud_from_row, the one place that maps a row to the HUD), the helicopter's pose,
 * the warnings, the verdict once touched down, and the ghost: the optimal landing at the same
 * time since the failure (the row's time_since_failure_s). Before the failure the ghost flies
 * with the helicopter; from the failure it is placed at the helicopter's distance at the failure
 * (session_summary.failure_distance_m) and at the optimal problem's failure height; after its
 * own touchdown it stays landed where it touched. Trails and the H-V track are the samples up
 * to the frame. The replay captures one sample per frame time of a whole flight before drawing;
 * the window captures one per frame as it flies and draws the newest.
 *
 * The live ghost (issue 12): flight_view_capture_live takes, with the session, the planner's
 * latest plan (sim/optimal/planner.h) at each capture. The ghost then flies that plan from the
 * helicopter's present position: its time is the sample's time since the failure, its heights
 * the plan's (height_ref_m - z) and its distance x_at_plan_state_m + the plan's distance, where
 * x_at_plan_state_m is the helicopter's distance at the plan's state time (the caller knows it:
 * live_ghost.h keeps it). The HUD's ghost markers show the plan's controls now, the ghost's trail
 * is the plan's path from now to its touchdown (where it would go, not where it went), the
 * touchdown zone is round the plan's touchdown, and the HUD's survivability gauge shows its E*
 * (flight_view_gauge_from_plan: "unknown" when stale, "last plan kept" when too short to
 * plan). Before the first plan the ghost is hidden. A view's captures are all live or all fixed;
 * a fixed view (flight_view_capture) is the replay's as it always was, bit for bit.
 *
 * Warnings: LOW ROTOR RPM is sim/model/low_rotor.h's warning (on below the helicopter's
 * low_rotor_warning_ratio of Omega_0, off again at that plus low_rotor_hysteresis_ratio),
 * evaluated at each sample in order, the function the low-rotor horn (audio/flight.h) uses on
 * the same rows: the window feeds both the same row each frame, so HUD and horn switch together;
 * VORTEX RING STATE inside sim/model/vortex_ring.h's region at the step's rotor state; both only
 * in flight (before the first gear contact).
 *
 * Units SI and radians. The view owns its samples and trails; the scenario and the ghost
 * trajectory of the definition must outlive it (they are pointed to, not copied). Nothing
 * prints. One thread.
 */
#ifndef AUTOROT_APP_FLIGHT_VIEW_H
#define AUTOROT_APP_FLIGHT_VIEW_H

#include <stdbool.h>
#include <stddef.h>

#include "render/render.h"
#include "sim/files/scenario.h"
#include "sim/files/telemetry.h"
#include "sim/optimal/planner.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/session.h"

typedef struct flight_view_def {
    const scenario *sc;
    model_opts opts; /* aerodynamics (the ghost's flapping is drawn with the same model) */
    /* The ghost: the optimal landing (times since the failure), or NULL for none. */
    const trajectory *ghost;
    double ghost_height_at_failure_m; /* its wheel height at t = 0 (h = this - z) */
} flight_view_def;

/* One sample: a physics step's state as a frame shows it. */
typedef struct flight_sample {
    long step;         /* physics steps flown when it was taken */
    telemetry_row row; /* that step's telemetry row */
    render_pose pose;  /* the helicopter */
    bool low_rotor_rpm, vortex_ring;
    bool on_ground; /* touched down at or before this step */
    render_verdict verdict;
    char verdict_reason[RENDER_REASON_MAX];
    render_pose ghost_pose;
    double ghost_collective, ghost_cyclic; /* the ghost's lever and stick, as render_hud's */
    /* The live ghost's (flight_view_capture_live); zero for a fixed view. */
    bool live;                  /* captured with a plan pointer */
    bool ghost_hidden;          /* live, and no plan to fly yet */
    double ghost_touchdown_x_m; /* live: the plan's touchdown, NaN without one */
    int path_first, path_count; /* live: the plan's path ahead in the view's pool */
    render_gauge_state gauge;   /* the HUD's gauge (OFF before the failure) */
    double gauge_e_star;        /* as render_hud's: NaN unless current */
    bool gauge_failed;
    double plan_age_s;         /* the shown plan's age (NaN without one) */
    replan_status plan_status; /* the latest solve's */
    uint64_t plan_seq;         /* 0: no plan yet */
} flight_sample;

typedef struct flight_view flight_view;

/* Returns NULL with msg when out of memory. */
flight_view *flight_view_create(const flight_view_def *d, char *msg, size_t msg_size);
void flight_view_destroy(flight_view *v);

/* Appends a sample of s's state now. Returns 0, or -1 when out of memory. */
int flight_view_capture(flight_view *v, const session *s);
/* The same with the live ghost: plan is planner_latest's at the session's time now (NULL: no
 * planner yet, as seq 0), x_at_plan_state_m the helicopter's distance at plan->state_time_s. */
int flight_view_capture_live(flight_view *v, const session *s, const planner_plan *plan,
                             double x_at_plan_state_m);

/* The gauge a plan shows at a time after the failure (engine_failed false: OFF). */
void flight_view_gauge_from_plan(const planner_plan *plan, bool engine_failed,
                                 render_gauge_state *state, double *e_star, bool *failed);

int flight_view_count(const flight_view *v);
const flight_sample *flight_view_sample(const flight_view *v, int k);
bool flight_view_has_ghost(const flight_view *v);
/* Where the ghost lands (the touchdown zone's centre), NaN before the failure or without one
 * (the live ghost: the last sample's plan's). */
double flight_view_ghost_touchdown_x_m(const flight_view *v);

/* What a frame shows besides the flight. */
typedef struct flight_view_opts {
    bool ghost;                         /* draw the ghost (when the view has one) */
    const render_hv_point *hv_boundary; /* the H-V unsafe region, or NULL */
    int hv_boundary_count;
    const char *hv_note; /* the inset's words when there is no region (render_hud.hv_note) */
} flight_view_opts;

/* Fills out for sample k; out points into v (trails, track) and o (boundary), valid until the
 * next capture or destroy. */
void flight_view_frame(const flight_view *v, int k, const flight_view_opts *o, render_frame *out);

/* The HUD's flight values from a telemetry row of helicopter p: rotor ratio, airspeed (the
 * forward speed u: no wind), height, rate of descent, pitch, and the lever and stick positions
 * (heli_collective_position, heli_cyclic_position). */
void flight_view_hud_from_row(const telemetry_row *r, const heli_params *p, render_hud *h);

/* The render camera of a scenario's camera. */
render_camera_kind flight_view_camera(scenario_camera_kind k);

#endif
