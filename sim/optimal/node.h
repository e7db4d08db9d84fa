/* node.h: the optimizer's per-node kernel, with exact first derivatives.
 *
 * At one collocation node: the time derivatives of the state and the path quantities of
 * Eq. 22 (blade angle of attack at 0.75R, dw/dt for the load factor), as functions of the
 * node's state and controls, after the power failure (engine torque 0). The induced velocity
 * is not an NLP variable: it is solved by the simulator's own solver (so the optimizer stays
 * on the inflow branch the simulator flies) and differentiated implicitly, dv/dp =
 * -(dR/dp)/(dR/dv). Every partial derivative comes from complex step over the kernel
 * (model_eval_given_v_c), exact to rounding.
 *
 * State order: rigid body (z, u, w, Theta, q, Omega); point mass (z, u, w, Omega).
 * Controls: (theta_0, theta_s) or (theta_0, phi). SI, radians.
 */
#ifndef AUTOROT_NODE_H
#define AUTOROT_NODE_H

#include <stdbool.h>

#include "sim/model/model.h"

#define NODE_NX_MAX 6
#define NODE_NU     2
#define NODE_COL_V  (NODE_NX_MAX + NODE_NU) /* column of v in the explicit form */
#define NODE_NIN    (NODE_NX_MAX + NODE_NU + 1)

/* Outputs: f[0..nx-1], the blade angle of attack, dw/dt, and (explicit form only) the
 * induced-flow residual R_v of docs/model.md 5.7, scaled by lambda_ref^4. */
enum { NODE_OUT_ALPHA_E = NODE_NX_MAX, NODE_OUT_DW, NODE_OUT_RESID, NODE_NOUT };

typedef struct node_eval {
    double out[NODE_NOUT];           /* f[0..nx-1], then alpha_e, dw/dt */
    double jac[NODE_NOUT][NODE_NIN]; /* d out / d x[j] in column j < nx, d out / d u[k] in
                                        column NODE_NX_MAX + k */
    model_eval e;                    /* the full evaluation */
} node_eval;

/* Number of states for the model's dynamics (6 or 4). */
int node_nx(const model *m);

/* Index of the named state in the model's state vector, or -1 (point mass: no pitch, q). */
enum { NODE_Z = 0, NODE_U, NODE_W, NODE_PITCH, NODE_Q, NODE_OMEGA };
int node_index(const model *m, int which);

/* Evaluates at (x, u); with want_jac also the Jacobian. *guess continues the inflow solve
 * (in/out, may be NULL). Returns the model's status. */
model_status node_evaluate(const model *m, const double *x, const double *u, bool want_jac,
                           model_guess *guess, node_eval *out);

/* The Hessian of sum_k w[k] out[k] with respect to the node's inputs (same column layout as
 * node_eval.jac, rows alike), by central differences of the exact gradient: about 1e-10
 * relative. base is the node's own evaluation (unused by central differences, kept for a
 * cheaper scheme). guess is copied, not updated. Returns the model's status
 * (MODEL_NONFINITE for a non-finite entry). */
model_status node_hessian(const model *m, const double *x, const double *u, const double *w,
                          const model_guess *guess, const node_eval *base,
                          double hess[NODE_NIN][NODE_NIN]);

/* The explicit form (docs/model.md 5.7's "optimizer with v as an algebraic variable"): outputs at
 * (x, u, v) with v given, including the residual; the Jacobian has v in column NODE_COL_V.
 * No root is solved, so nothing here is singular as the thrust goes to zero. */
model_status node_evaluate_v(const model *m, const double *x, const double *u, double v,
                             bool want_jac, node_eval *out);

/* Its Hessian of sum_k w[k] out[k] over (x, u, v), central differences of the exact gradient,
 * the upper triangle only (the lower is its copy). */
model_status node_hessian_v(const model *m, const double *x, const double *u, double v,
                            const double *w, double hess[NODE_NIN][NODE_NIN]);

#endif
