/* model.h: the paper's helicopter model as a pure right-hand side (docs/model.md 3-12).
 *
 * A `model` bundles the parameters, the derived constants for one air density and the
 * run-time choices (aerodynamics modified or simple, dynamics rigid or point-mass, and the
 * paper-literal switches of docs/model.md). It is plain data: make one with model_init and pass it
 * by const pointer; nothing here allocates, prints or keeps state between calls.
 *
 * State (SI, the paper's axes): z height loss (down +), u forward speed, w rate of descent
 * (down +), Theta pitch attitude (nose-up +), q pitch rate, Omega rotor speed, x distance.
 * Controls: collective theta_0 at 0.75R and longitudinal cyclic theta_s (nose-up +); for the
 * point mass the second control is the tip-path-plane attitude phi instead of theta_s.
 *
 * The induced velocity v (over Omega R) is the one implicit unknown (docs/model.md 5.7): given v
 * everything is explicit. model_eval_given_v is that explicit kernel (also compiled for
 * complex numbers, for the optimizer's complex-step derivatives: model_eval_given_v_c); its
 * `residual` is R_v, zero at the consistent v. model_eval solves R_v = 0 first.
 */
#ifndef AUTOROT_MODEL_H
#define AUTOROT_MODEL_H

#include <stdbool.h>

#include "sim/model/heli.h"

typedef enum model_aero {
    MODEL_AERO_MODIFIED = 0, /* vortex-ring induced flow (C1 = 1/2) and root stall */
    MODEL_AERO_SIMPLE,       /* momentum induced flow (C1 = 1, C2 = 0), no stall */
} model_aero;

typedef enum model_dyn {
    MODEL_DYN_RIGID = 0,  /* states z,u,w,Theta,q,Omega; controls theta_0, theta_s */
    MODEL_DYN_POINT_MASS, /* states z,u,w,Omega; controls theta_0, phi (docs/model.md 11) */
} model_dyn;

/* Run-time choices. Zero-initialised means the normative model of docs/model.md; each `literal_`
 * or `_off` switch gives the paper-literal (or other named) alternative. */
typedef struct model_opts {
    model_aero aero;
    model_dyn dyn;
    bool lambda_literal;        /* MODEL 4: (mu_T, lambda_T) in Eqs. 9 and 14, as the OCR prints */
    bool stall_literal;         /* MODEL 6.2: x_a = 0 (printed Eq. 10) */
    bool ch_profile_literal;    /* MODEL 6.3: profile H-force weighted with m_4 (OCR) not m_2 */
    bool hover_reg_off;         /* MODEL 5.3: epsilon = 0 (invalid at hover) */
    bool climb_blend_off;       /* MODEL 5.4: Eq. 5 in climb too */
    bool second_order;          /* MODEL 6.3: the O(mu^2) and twist terms the paper drops */
    bool flap_q_derived;        /* MODEL 7.2: the derived pitch-rate flapping bracket */
    bool hub_offset_consistent; /* MODEL 8: x_beta (xbar_beta - x_beta) in Eq. 9d */
    bool cm_q_term_off;         /* MODEL 8: drop the aerodynamic q term of Eq. 9d */
    bool stab_lift_in_forces;   /* MODEL 3: stabilizer lift in Eqs. 1b-1c (off in the paper) */
    bool smooth;                /* smoothed kinks for the optimizer (MODEL 6.2, 9) */
} model_opts;

typedef struct model {
    heli_params p;
    heli_derived d;
    model_opts opts;
    double c1, c2;           /* induced-flow constants of Eq. 8 for the chosen aerodynamics */
    double hover_eps;        /* MODEL 5.3 regularisation (0.05, or 0 when switched off) */
    double climb_delta;      /* MODEL 5.4 blend width (0.2) */
    double lambda_ref;       /* MODEL 5.7 residual scale (0.0476) */
    double rho_s_r2;         /* rho S (Omega_0 R)^2, N: the force scale at nominal speed */
    double smooth_eps_delta; /* opts.smooth: width of smax(Delta, 0) in the stall edges */
    double smooth_eps_x;     /* opts.smooth: width of the clamps of the edges to [0, B] */
} model;

/* Fills m for heli at air density rho with the options (NULL: normative defaults). */
void model_init(model *m, const heli_params *heli, double rho_kg_m3, const model_opts *opts);

/* Names of the options for the command line and files; -1 when unknown. */
const char *model_aero_name(model_aero a);
int model_aero_from_name(const char *name);
const char *model_dyn_name(model_dyn d);
int model_dyn_from_name(const char *name);
/* All the names, in the enums' order, NULL-terminated (the command line's choices). */
const char *const *model_aero_names(void);
const char *const *model_dyn_names(void);

/* Indices of the kernel's state and control vectors. */
enum { MODEL_U = 0, MODEL_W, MODEL_PITCH, MODEL_Q, MODEL_OMEGA, MODEL_NX_KERNEL };
enum { MODEL_COLLECTIVE = 0, MODEL_CYCLIC, MODEL_NU }; /* MODEL_CYCLIC is phi for the point mass */

/* Everything one evaluation computes (the log outputs of docs/model.md 10). Angles in rad, forces
 * in N, moments in N m, ratios over Omega R. Derivatives are in the paper's axes. */
#define MODEL_EVAL_FIELDS(T)                                                                       \
    T mu_h, nu_h, lambda_h;         /* hub plane */                                                \
    T mu_t, nu_t, lambda_t;         /* tip-path plane */                                           \
    T v, vbar, chi;                 /* induced velocity, sqrt(C_T/2), v/vbar */                    \
    T mu_hat, nu_hat, sin2_alpha_r; /* induced-flow arguments (MODEL 5) */                         \
    T beta_c, theta_s_eff;          /* flapping; feathering used in Eq. 9 */                       \
    T x_a, x_b;                     /* stalled band edges */                                       \
    T c_t, c_h, c_q, c_my;                                                                         \
    T thrust_n, hforce_n, torque_n_m, hub_moment_n_m, t_b_n, h_b_n;                                \
    T stab_aoa_rad, stab_lift_n, gamma_rad, fuselage_drag_n;                                       \
    T alpha_e_rad;                /* blade angle of attack at 0.75R (Eq. 22c) */                   \
    T residual;                   /* R_v of MODEL 5.7 (zero at the solution) */                    \
    T du, dw, dpitch, dq, domega; /* right-hand side (1b-1f); dz = w, dx = u */

typedef struct model_eval {
    MODEL_EVAL_FIELDS(double)
} model_eval;

typedef struct model_eval_c {
    MODEL_EVAL_FIELDS(double _Complex)
} model_eval_c;

/* The explicit kernel: x[MODEL_NX_KERNEL] = (u, w, Theta, q, Omega), c[2] = (theta_0,
 * theta_s or phi), v the induced velocity over Omega R, qe the engine torque (N m). */
void model_eval_given_v(const model *m, const double *x, const double *c, double v, double qe,
                        model_eval *out);
void model_eval_given_v_c(const model *m, const double _Complex *x, const double _Complex *c,
                          double _Complex v, double _Complex qe, model_eval_c *out);

/* Status of a full evaluation. */
typedef enum model_status {
    MODEL_OK = 0,
    MODEL_NO_INFLOW_ROOT, /* the induced-flow equation had no root (should not happen) */
    MODEL_NONFINITE,      /* a non-finite input or result */
    MODEL_ROTOR_STOPPED,  /* Omega <= 0: the blade-element model has no meaning */
} model_status;

/* Continuation memory of the induced-velocity solve: the last root and the residual's slope
 * there (0 when unknown). Zero-initialised means "no guess". */
typedef struct model_guess {
    double v;
    double slope;
} model_guess;

/* Full evaluation: solves R_v = 0 for v, then evaluates the kernel. With guess NULL (or v not
 * positive) it takes the largest root by a scan from above (MODEL 5.7, 6.5); with a guess it
 * continues the branch of the guess (the simulation's hysteresis), falling back to the scan,
 * and updates the guess. */
model_status model_eval_full(const model *m, const double *x, const double *c, double qe,
                             model_guess *guess, model_eval *out);

/* The simple model's root selection (MODEL 5.6) and the modified model's root, as functions
 * of (mu_hat, nu_hat) alone: the induced-velocity ratio chi = v/vbar of the paper's Fig. 4. */
double model_inflow_chi(const model *m, double mu_hat, double nu_hat);

/* The modified model's residual F(chi) and its derivative (MODEL 5.2), for tests and curves. */
double model_inflow_f(const model *m, double chi, double mu_hat, double nu_hat, double *dfdchi);

/* All positive roots of Glauert's quartic chi^2 (mu^2 + (chi - nu)^2) = 1, ascending; returns
 * how many (1 to 3). */
int model_glauert_roots(double mu_hat, double nu_hat, double roots[4]);

const char *model_status_message(model_status s);

/* The rotor's pieces on their own (double precision), for unit tests and curves. Hub-plane
 * (mu, lambda) unless lambda_literal. */
void model_stall_edges(const model *m, double lambda, double theta0, double *x_a, double *x_b);
void model_blade_coeffs(const model *m, double mu, double lambda, double theta0, double theta_s,
                        double beta_c, double qbar, double *c_t, double *c_h, double *c_q);
double model_flapping(const model *m, double omega_rad_s, double mu, double lambda, double theta0,
                      double theta_s, double qbar);

#endif
