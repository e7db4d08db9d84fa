/* scenario_optimal.h: the optimal landing from a scenario's power failure (the ghost).
 *
 * The helicopter flies the scenario's powered trim until the failure; the failure state is
 * that trim at the failure height (the initial height plus what the flight path gained or lost
 * before the failure, or the trigger height). From there landing.c solves the optimal landing.
 * The trajectory's times are seconds since the failure; height_at_failure_m and
 * distance_at_failure_m place it in the scenario's world (height = h_f - z, distance =
 * x_f + distance_m).
 */
#ifndef AUTOROT_SCENARIO_OPTIMAL_H
#define AUTOROT_SCENARIO_OPTIMAL_H

#include <stddef.h>

#include "sim/files/scenario.h"
#include "sim/optimal/landing.h"

/* Fill with scenario_optimal_def_default, then change fields (sim/model/def_stamp.h). */
typedef struct scenario_optimal_def {
    unsigned stamp;       /* set by scenario_optimal_def_default (DEF_STAMP); do not set */
    model_aero aero;      /* default modified */
    model_dyn dyn;        /* default rigid */
    int intervals;        /* default 100 */
    ocp_method method;    /* default trapezoidal (ocp_def_default) */
    int print_level;      /* IPOPT's, default 0 */
    bool wheel_clearance; /* default true: no wheel on the ground before the touchdown */
    bool rate_limits;     /* default true: the helicopter's control rate limits and the pilot's
                             effort (ocp_def_flyable: a pilot can fly it), falling back to the paper's
                             unlimited controls when that     problem has no solution; false: unlimited
                             only
                           */
    /* Fig. 11: a prescribed collective history (seconds since the failure), the cyclic
     * optimised; n_prescribed = 0: both free (the optimal landing). */
    int n_prescribed;
    double prescribed_t_s[OCP_PRESCRIBED_MAX];
    double prescribed_collective_rad[OCP_PRESCRIBED_MAX];
} scenario_optimal_def;

/* Modified aerodynamics, rigid body, 100 trapezoidal intervals, wheel clearance and rate
 * limits; scenario_optimal_solve refuses a definition this did not fill. */
void scenario_optimal_def_default(scenario_optimal_def *d);

typedef struct scenario_optimal {
    landing_result landing;       /* solver record, trim, trajectory (owned) */
    double height_at_failure_m;   /* wheel height when the engine fails */
    double distance_at_failure_m; /* distance flown before the failure */
    double failure_time_s;        /* world time of the failure */
    bool rate_limited;            /* the solution respects the control rate limits */
    char fallback[400];           /* why the rate-limited problem was dropped, or empty */
} scenario_optimal;

/* Solves; with rate limits asked and no solution under them (in a low hover failure the rotor
 * can decay below its limit before a rate-limited collective is down), solves again without
 * them and says why in out->fallback. out->landing.traj is allocated even when the solver fails (it
 * holds the last iterate), so callers free it with scenario_optimal_free in every case. Returns the
 * status; msg says what went wrong when it is not OCP_SUCCESS or OCP_ACCEPTABLE. */
ocp_status scenario_optimal_solve(const scenario *sc, const scenario_optimal_def *def,
                                  scenario_optimal *out, char *msg, size_t msg_size);
void scenario_optimal_free(scenario_optimal *so);

/* The landing definition scenario_optimal_solve solves for sc (filled by landing_def_default,
 * then the model, limits and settings of def); rated: with the helicopter's rate limits and the
 * pilot's effort (ocp_def_flyable), else the paper's unlimited controls. */
void scenario_optimal_landing_def(const scenario *sc, const scenario_optimal_def *def, bool rated,
                                  landing_def *ld);

#endif
