/* trim.h: steady flight of the model (docs/model.md 14), the initial condition of every run.
 *
 * Powered trim at horizontal speed u and flight-path angle gamma (w = -u tan gamma, q = 0,
 * Omega given): unknowns pitch attitude, collective, cyclic and engine torque (point mass:
 * phi, collective, engine torque). Steady autorotation at (u, Omega): engine torque 0, unknowns
 * pitch, collective, cyclic and the rate of descent w. Newton with a central-difference
 * Jacobian. Pure functions: no allocation, no printing; a failure returns a status and a
 * message that names what could not be met (e.g. more power than the engine has).
 */
#ifndef AUTOROT_TRIM_H
#define AUTOROT_TRIM_H

#include <stddef.h>

#include "sim/model/model.h"

typedef struct trim_request {
    double speed_mps;       /* horizontal speed u, >= 0 */
    double flight_path_rad; /* gamma, positive climbing (powered only) */
    int autorotation;       /* nonzero: steady autorotation, engine torque 0 */
    double omega_rad_s;     /* rotor speed; 0 means the nominal Omega_0 */
} trim_request;

typedef struct trim_result {
    double
        x[MODEL_NX_KERNEL];   /* u, w, Theta, q = 0, Omega (Theta = phi + i_s for the point mass) */
    double c[MODEL_NU];       /* collective, cyclic (phi for the point mass) */
    double engine_torque_n_m; /* Q_e (0 in autorotation) */
    double power_w;           /* Q_e Omega, power required at the main rotor */
    double power_available_w; /* the engine's limit at the rotor */
    double descent_rate_mps;  /* w: the rate of descent (negative in a climb) */
    model_eval eval;          /* the full evaluation at the trim point */
    int iterations;
} trim_result;

typedef enum trim_status {
    TRIM_OK = 0,
    TRIM_BAD_REQUEST,    /* a value outside the model's range */
    TRIM_NO_CONVERGENCE, /* Newton did not converge */
    TRIM_POWER_EXCEEDED, /* needs more power than the engine has */
    TRIM_CONTROL_LIMIT,  /* needs a collective or cyclic outside the rigging */
    TRIM_MODEL_ERROR,    /* the model failed during the iteration */
} trim_status;

/* Solves the request. On failure out holds the last iterate and msg (if not NULL) says why.
 * TRIM_POWER_EXCEEDED and TRIM_CONTROL_LIMIT still fill out with the converged point. */
trim_status trim_solve(const model *m, const trim_request *rq, trim_result *out, char *msg,
                       size_t msg_size);

#endif
