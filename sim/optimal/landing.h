/* landing.h: the optimal landing from a power failure (Eqs. 19-21, docs/model.md 15.3).
 *
 * From powered trim at height h0, horizontal speed u0 and flight-path angle gamma0, the engine
 * fails at t = 0; for the pilot's delay (phase A) the controls stay at trim, which landing.c
 * integrates with RK4; then the ocp (phase B) minimises the touchdown ellipse. The first solve
 * starts from a simulated glide with a crude flare; later solves may warm-start from the last
 * solution, which is how the H-V sweeps continue along the boundary. A landing owns its ocp and
 * can be solved for many (h0, u0) at the same flight-path angle. safe iff E* <= 1.
 */
#ifndef AUTOROT_LANDING_H
#define AUTOROT_LANDING_H

#include <stdbool.h>
#include <stddef.h>

#include "sim/model/integrate.h"
#include "sim/model/trim.h"
#include "sim/optimal/ocp.h"
#include "sim/optimal/trajectory.h"

/* Fill with landing_def_default, then change fields (sim/model/def_stamp.h). */
typedef struct landing_def {
    unsigned stamp;         /* set by landing_def_default (DEF_STAMP); do not set */
    ocp_def ocp;            /* model, method, intervals, limits, solver settings; its
                               height_loss_m is ignored (each solve gives its height) */
    double flight_path_rad; /* gamma0 of the powered trim, climb + */
    double pilot_delay_s;   /* phase A, the paper's 0.5 s */
} landing_def;

/* Defaults: ocp_def_default, 0.5 s delay, level flight; the caller sets the model and limits.
 * landing_create refuses a definition this did not fill. */
void landing_def_default(landing_def *d);

typedef struct landing_result {
    ocp_result ocp;           /* the solver's record */
    trim_result trim;         /* the powered trim at the failure */
    double state_at_delay[6]; /* phase B's start (the model's state order) */
    trajectory traj;          /* phase A and B, from the failure to the touchdown */
} landing_result;

typedef struct landing landing;

landing *landing_create(const landing_def *def, char *err, size_t err_size);
void landing_destroy(landing *l);

/* Solves the landing from height h0 and speed u0; OCP_WARM and OCP_REPLAN continue from the
 * last solution (ocp.h), OCP_COLD starts from a flown guess. res->traj is allocated
 * (landing_result_free). Returns the ocp status; OCP_MODEL_ERROR with a message if the trim or
 * phase A fail. */
ocp_status landing_solve(landing *l, double height_m, double speed_mps, ocp_start start,
                         landing_result *res);
void landing_result_free(landing_result *res);

/* The model the landing's NLP uses (smoothed) and its definition. */
const landing_def *landing_get_def(const landing *l);

/* Phase A: the trim at (u0, gamma0) and the frozen-control flight over the delay, sampled
 * every 10 ms into traj (allocated). Returns 0 or -1 with msg. */
int landing_phase_a(const model *m, double speed_mps, double flight_path_rad, double delay_s,
                    trim_result *trim, trajectory *traj, char *msg, size_t msg_size);

/* Flight from s0 (t0_s seconds since the failure) with the controls held at c (the pilot's
 * delay) for duration_s, engine off: RK4 at 1 ms, sampled every 10 ms into traj (allocated; two
 * samples for no delay). g0 continues the inflow solve (NULL: from rest). Returns 0 or -1 with
 * msg. */
int landing_hold(const model *m, const model_state *s0, const double c[2], const model_guess *g0,
                 double t0_s, double duration_s, trajectory *traj, char *msg, size_t msg_size);

/* The shortest reload of an unloaded rotor (thrust at or below zero, which the landing problem's
 * inflow does not take: its induced velocity keeps the sign of positive thrust): from s0 (t0_s
 * since the failure) the collective rises at the helicopter's rate limit (unlimited: its full
 * travel in half a second), the cyclic held, until the thrust reaches thrust_min_n or max_s
 * have passed; RK4 at 1 ms, sampled every 10 ms and at the end into traj (allocated), the
 * controls then into c_end. Returns 0 or -1 with msg. */
int landing_reload(const model *m, const model_state *s0, const double c[2], const model_guess *g0,
                   double t0_s, double thrust_min_n, double max_s, trajectory *traj,
                   double c_end[2], char *msg, size_t msg_size);

/* The cold-start guess for phase B from s0 (t0_s since the failure; s0.z_m the height lost so
 * far, h0_m at the touchdown): a glide governed at the autorotation trim glide (NULL: a fixed
 * 4.5 deg collective), a cyclic flare below 25 m and a collective pull below 8 m, flown with
 * RK4 to the ground. Allocates out; returns 0 or -1. */
int landing_guess_flight(const model *m, const trim_result *glide, double t0_s,
                         const model_state *s0, double h0_m, trajectory *out);

/* The autorotation trim at 50 kt that landing_guess_flight glides at. Returns 0 or -1. */
int landing_glide_trim(const model *m, trim_result *glide);

#endif
