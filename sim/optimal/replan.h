/* replan.h: the landing problem from any state in flight, re-planned as the flight goes on
 * (issue 12: the live ghost and the survivability gauge; planner.h runs it on a thread).
 *
 * After the power failure, from the helicopter's state now (its height above the ground, u, w,
 * Theta, q, Omega, the controls now, its time since the failure) and the pilot's delay still to
 * run (zero once the pilot is flying): the controls stay where they are for the rest of the
 * delay (phase A, RK4 at 1 ms), then the optimal landing from there (phase B, the ocp) in the
 * flyable form of the ghost (ocp_def_flyable: the helicopter's rate limits, starting from the
 * controls now, and the pilot's effort; the wheels' clearance). Its E* is the touchdown
 * ellipse of that landing, the smallest the helicopter can still reach within its limits:
 * E* <= 1 means a safe landing still exists.
 *
 * A replan keeps one ocp across solves. The first solve (and the first after a failed one or
 * replan_reset) starts cold, from a flown glide; later ones start from the previous plan
 * shifted in time (ocp_shift: its remaining flight on the shorter horizon, every multiplier
 * moved with it) and take a few Newton steps from the new state (OCP_REPLAN). A warm re-plan
 * that fails is solved once more cold from the same state (retry_cold).
 *
 * Too short to plan: below height_min_m at the end of the delay, or when the previous plan's
 * time to go (its touchdown time less the new start's) is under time_to_go_min_s, replan_solve
 * returns REPLAN_TOO_SHORT without solving; the caller keeps its last plan (the helicopter is in
 * its last second of flare, where the mesh would be a few milliseconds and the touchdown's
 * conditions decide everything). A solve never fails silently: every outcome is a status with a
 * message.
 *
 * Units SI, radians; times are seconds since the failure. The plan's heights are
 * height_ref_m - z (z, the model's height loss, is measured from a reference the replan fixes
 * at its first solve, so that the stored solution keeps its heights from solve to solve); its
 * distances are from the state's position. A replan owns its ocp and IPOPT problem and is used
 * from one thread at a time (Debian's IPOPT solves one problem at a time per process).
 */
#ifndef AUTOROT_REPLAN_H
#define AUTOROT_REPLAN_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/files/scenario.h"
#include "sim/model/def_stamp.h"
#include "sim/optimal/ocp.h"
#include "sim/optimal/trajectory.h"
#include "sim/world/world.h"

/* Fill with replan_def_default (or replan_def_from_scenario), then change fields
 * (sim/model/def_stamp.h). */
typedef struct replan_def {
    unsigned stamp;          /* set by replan_def_default (DEF_STAMP); do not set */
    ocp_def ocp;             /* the problem: model, limits, transcription, solver settings; its
                                height_loss_m is ignored (the replan sets the reference) */
    double height_min_m;     /* no plan below this height after the delay (default 1 m) */
    double time_to_go_min_s; /* no plan with less than this left of the last one (1 s) */
    bool retry_cold;         /* a failed warm re-plan is solved again cold (default true) */
    double recovery_s;       /* a state outside the limits gets back inside them over this
                                (ocp_set_recovery; default 1.5 s, 0: none) */
    int max_iterations_warm; /* a warm re-plan's iteration limit (default 60; the cold solve's
                                is ocp.max_iterations, default 300 here) */
    int acceptable_iterations_warm; /* a warm re-plan stops at IPOPT's acceptable point after
                                       this many acceptable iterates in a row (ocp_set_acceptable;
                                       default 0: off; the gauge's: replan_def_gauge) */
    double acceptable_tol_warm;     /* that point's scaled NLP error (default 1e-3) */
    double acceptable_constr_viol_tol_warm; /* and constraint violation (default 1e-3) */
    /* The survivability gauge's (replan_def_gauge; each off by default): */
    bool blend_start; /* a warm re-plan's shifted plan made to start where the helicopter
                         is (ocp_set_blend_start) */
    bool warm_stop_at_restoration;   /* a warm re-plan that enters IPOPT's restoration phase
                                        gives way to the cold start there
                                        (ocp_set_stop_at_restoration) */
    int max_iterations_lost;         /* once the last plan found clearly no safe landing (E* above
                                        2), a warm re-plan's limit (0: max_iterations_warm) */
    int max_iterations_lost_cold;    /* and its cold retry's (0: ocp.max_iterations) */
    int max_iterations_lost_total;   /* and all its attempts' together: past it with none
                                        converged, REPLAN_KEPT (0: no limit) */
    bool certify_lost;               /* the height-rate bound first (replan_lost_bound): a state
                                        it certifies has no safe landing is answered REPLAN_LOST
                                        without a solve; so is a pilot's delay that ends on the
                                        ground */
    bool retry_held;                 /* with no plan to shift and the cold start failed, one more
                                        from the controls held to the ground (at most
                                        max_iterations_lost_cold) */
    int certify_safe_iterations;     /* outside the lost regime, a warm re-plan past this many
                                        iterations stops at the first feasible point with E at
                                        most 1 (ocp_set_stop_below: a safe landing certified, E*
                                        an upper bound; 0: off) */
    double certify_safe_after_s;     /* and past this long on the wall clock, whatever its
                                        iterations (ocp_set_stop_below_after; 0: off; the
                                        planner's ASYNC mode only) */
    int max_iterations_warm_closing; /* outside the lost regime, a warm re-plan at its limit
                                        goes on while it is closing in, to this many in all
                                        (ocp_set_closing: violation at most 5e-2, dual
                                        infeasibility 5; 0: off) */
    double certify_lost_above;       /* a cold attempt stops once its barrier's gap leaves E*
                                        above this (ocp_set_stop_above: no safe landing, E* an
                                        estimate from above; 0: off) */
} replan_def;

/* ocp_def_default but tolerance 1e-4 and 300 iterations, 1 m, 1 s, retry cold, 1.5 s
 * recovery, 60 warm iterations; the caller sets the model and limits. The tolerance: IPOPT's
 * 1e-7 (the ghost's) costs 17 iterations a re-plan at p50 over a flight-test pilot's flight of
 * the default scenario, 1e-4 costs 3, and leaves E* 0.1-0.5 % above its converged value (high,
 * as an interior point stops before its barrier is down), a few thousandths at E* = 1. */
void replan_def_default(replan_def *d);

/* The ghost's problem for sc (scenario_optimal's: modified aerodynamics, rigid body, 100
 * trapezoidal intervals, wheel clearance, the helicopter's rate limits and the pilot's effort),
 * on one thread (threads = 1: the planner's thread is the solver's). Fills d from
 * replan_def_default. */
void replan_def_from_scenario(replan_def *d, const scenario *sc);

/* The survivability gauge's setting of d (the live ghost, and bench_planner as the window's):
 * a warm re-plan stops at an acceptable point after 5 acceptable iterates in a row, at 1e-3
 * (ten times the tolerance) and a constraint violation of 1e-3. Over a flight-test pilot's
 * flight of the default scenario, in the window's chain of re-plans, it stops the one warm
 * re-plan that crept to the 60-iteration limit (5 iterations instead of 60 and a cold 39, E*
 * 0.5 % off the cold solve's), and changes no other plan's E* in the fourth figure. The optimal
 * pilot keeps its re-plans converged (its landings were tuned so). */
void replan_def_gauge(replan_def *d);

/* The height-rate bound: a lower bound on the elastic landing problem's E* (ocp_def.elastic)
 * from a start h_m above the ground sinking at w_mps (down +), whose load factor is at most the
 * limit n_max. The load factor n = 1 - (dw/dt)/g is the problem's own (Eq. 22b), so with n <=
 * n_max + e_n the sink falls at most (n_max - 1 + e_n) g: a landing that has not stopped
 * sinking before the ground (w^2 > 2 a H, H the height it may fall, the wheels' elastic excess
 * e_w below the ground included) touches down at w^2 >= w0^2 - 2 a h, and one that stops needs
 * e_n and e_w with w0^2 <= 2 a H. E* >= the least of e_n / tol_n + e_w / tol_w + (w_td / w_s)^2
 * over both (ocp_limit_tolerance's tolerances): the cheapest way to stop the sink in the height
 * left, or the touchdown sink when not. 0 when nothing can be said (climbing, or the start
 * beyond the load factor limit, whose recovery relaxes it). It holds for the problem in
 * continuous time; the collocated one, which keeps the load factor at its nodes, agrees to its
 * mesh's accuracy. */
double replan_lost_bound(const replan_def *d, double h_m, double w_mps, double load_factor);

/* The helicopter now. */
typedef struct replan_state {
    double time_since_failure_s;
    double height_m; /* wheel height above the ground at zero pitch (the paper's h) */
    double u_mps, w_mps, pitch_rad, q_rad_s, omega_rad_s;
    double collective_rad, cyclic_rad; /* the controls now */
    double delay_remaining_s;          /* the pilot's delay still to run (0: flying) */
} replan_state;

/* From a world snapshot after the failure, with the scenario's pilot delay. Returns 0, or -1
 * if the engine has not failed. */
int replan_state_from_snapshot(const world_snapshot *s, double pilot_delay_s, replan_state *out);

typedef enum replan_status {
    REPLAN_OK = 0,      /* solved: e_star and traj are the landing from the state */
    REPLAN_TOO_SHORT,   /* below the planning floor (message says which): keep the last plan */
    REPLAN_FAILED,      /* the solver did not converge (ocp holds its status and message) */
    REPLAN_BAD_STATE,   /* a state that is not finite, or that the model cannot fly */
    REPLAN_LOST,        /* no safe landing, certified without a solve (replan_def.certify_lost):
                           e_star is a lower bound on E* (> 1); traj the cold guess's glide to
                           the ground from the state (or the held delay's flight to it), not an
                           optimum */
    REPLAN_KEPT,        /* the last plan found clearly no safe landing, and this state's attempts
                           did not converge within max_iterations_lost_total: the last verdict
                           stands (no safe landing does not come back by itself: planner.c),
                           the caller keeps its plan; no traj */
    REPLAN_INTERRUPTED, /* replan_set_interrupt's function stopped the solve: nothing is
                           planned, and the replan is as before the call (replan_undo) */
} replan_status;

typedef struct replan_result {
    replan_status status;
    char message[256];
    ocp_result ocp;      /* the last solve's record (when one ran) */
    double state_time_s; /* the state's time since the failure */
    double e_star;       /* E at the plan's touchdown (REPLAN_OK), else -1 */
    int iterations;      /* over this call's solves (a warm one and its cold retry) */
    double solve_time_s; /* likewise, the solver's wall time */
    bool warm;           /* the kept solve started from the shifted previous plan */
    bool bounded;        /* REPLAN_OK at a point short of the optimum, e_star an upper bound on
                            E*: a safe landing found (replan_def.certify_safe_iterations), or a
                            landing whose E stays above certify_lost_above by the barrier's gap
                            (no safe landing: `above`) */
    bool above;          /* the latter: E* is above certify_lost_above, estimated */
    double height_ref_m; /* the plan's heights are height_ref_m - z */
    double reload_s;     /* how long the plan reloads an unloaded rotor before it is optimal
                            (replan_solve; 0: the rotor was loaded) */
    trajectory traj;     /* REPLAN_OK: from the state's time (the delay held, then phase B) to
                            the touchdown; else empty. Owned: replan_result_free */
} replan_result;

typedef struct replan replan;

/* Returns NULL with a message if the definition is out of range or memory runs out. */
replan *replan_create(const replan_def *def, char *err, size_t err_size);
void replan_destroy(replan *r);

/* Forgets the last plan: the next solve starts cold (a new flight). */
void replan_reset(replan *r);

/* Solves from st into res (res->traj allocated when REPLAN_OK). Returns res->status. */
replan_status replan_solve(replan *r, const replan_state *st, replan_result *res);
void replan_result_free(replan_result *res);

/* The height-rate bound (replan_lost_bound) of st as replan_solve would first find it, without
 * a solve: > 1 certifies that st has no safe landing, and replan_solve answers it REPLAN_LOST.
 * 0 where it cannot say, and where replan_solve would not plan st by the bound: a pilot's delay
 * still to run (replan_solve flies it first), below height_min_m, or within time_to_go_min_s
 * of the last plan's touchdown. An unloaded rotor is reloaded first, as replan_solve does (RK4
 * at 1 ms for under 0.1 s in the dive); else one evaluation of the model. */
double replan_state_lost_bound(replan *r, const replan_state *st);

/* From the next solve on: fn(ctx) is asked at each of the solver's iterations, and true gives
 * the solve up (REPLAN_INTERRUPTED). fn runs inside replan_solve, on its thread. NULL: none. */
void replan_set_interrupt(replan *r, bool (*fn)(void *ctx), void *ctx);

/* Puts the replan back as it was before the last replan_solve (its plan to shift, its regime),
 * as if that solve had been interrupted at once: the emulated planner's way of giving up a
 * solve it has already made (planner.c). */
void replan_undo(replan *r);

const char *replan_status_name(replan_status s);
const replan_def *replan_get_def(const replan *r);

#endif
