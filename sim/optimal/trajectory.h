/* trajectory.h: a time-indexed flight (the optimal landing, the ghost) with interpolation.
 *
 * Samples at increasing times since the power failure, each with the full rigid-body state
 * (z, u, w, Theta, q, Omega; the point mass fills Theta = phi + i_s and q = 0), the controls
 * (theta_0, theta_s; the point mass: theta_0, phi), the distance flown and the diagnostics the
 * figures need. Between samples, states interpolate linearly; controls linearly, or
 * quadratically through each (mesh, midpoint, mesh) triple for a Hermite-Simpson solution,
 * which is the control representation the collocation used. The trajectory owns its arrays;
 * trajectory_free releases them.
 */
#ifndef AUTOROT_TRAJECTORY_H
#define AUTOROT_TRAJECTORY_H

#include <stdbool.h>

#include "sim/model/model.h"

enum { TRAJ_Z = 0, TRAJ_U, TRAJ_W, TRAJ_PITCH, TRAJ_Q, TRAJ_OMEGA, TRAJ_NX };

typedef struct trajectory {
    int n;                   /* samples */
    model_dyn dyn;           /* which controls: (theta_0, theta_s) or (theta_0, phi) */
    bool quadratic_controls; /* Hermite-Simpson triples from sample quad_start on */
    int quad_start;          /* first sample of the collocated part (after the delay) */
    double *t_s;             /* time since the failure */
    double *x;               /* n x TRAJ_NX */
    double *u;               /* n x 2 */
    double *distance_m;      /* integral of u */
    double *v_mps;           /* induced velocity */
    double *alpha_e_rad;     /* blade angle of attack at 0.75R */
    double *load_factor;     /* 1 - (dw/dt)/g */
    double *nu_hat;          /* descent ratio nu_T/vbar (vortex-ring locus) */
    double *alpha_r_rad;     /* rotor angle of attack atan(nu_T/mu_T) */
} trajectory;

/* Allocates n samples (zeroed). Returns 0 or -1 (out of memory; t left empty). */
int trajectory_alloc(trajectory *t, int n);
void trajectory_free(trajectory *t);
int trajectory_copy(trajectory *dst, const trajectory *src);

/* State and controls at time t_s (clamped to the ends). */
void trajectory_sample(const trajectory *t, double t_s, double *x, double *u);

/* Fills distance_m by integrating u (trapezoid) from 0 at the first sample. */
void trajectory_integrate_distance(trajectory *t);

double trajectory_end_time(const trajectory *t);

/* a (the pilot's delay, sampled) then b (the collocated landing, whose first sample is a's last)
 * into out (allocated): a without its last sample, b from quad_start = a->n - 1, the distance
 * integrated from 0 at a's first sample. Returns 0 or -1 (out of memory). */
int trajectory_join(const trajectory *a, const trajectory *b, trajectory *out);

#endif
