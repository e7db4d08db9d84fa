/* ocp.c: the collocation NLP and its IPOPT callbacks (see ocp.h): the objective, the node
 * evaluations, the Hessian's assembly, creation and the solve. The constraint rows are
 * ocp_rows.c's blocks, which every callback here walks (ocp_internal.h). */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include "sim/optimal/ocp.h"
#include "sim/base/clock.h"

#include <math.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sim/optimal/ocp_internal.h"
#include "sim/optimal/parallel.h"
#include "sim/optimal/psd.h"

/* The convexified blocks' eigenvalue floor, relative to the block's largest: measured over ten
 * cold failures (the ghost's problem) 1e-8: 804 iterations, 1e-4: 777, 1e-3: 717, 1e-2: 859;
 * the paper's problem 1105, 1073, 1109. */
#define OCP_CONVEX_FLOOR 1e-4

/* One node's evaluation in whichever form the problem uses. */
static model_status ocp_node(ocp *o, const double *y, int j, bool jac, node_eval *out)
{
    double x[NODE_NX_MAX], u[NODE_NU];
    ocp_unscale(o, y, j, x, u);
    if (o->v_var) return node_evaluate_v(&o->def.model, x, u, ocp_v(o, y, j), jac, out);
    return node_evaluate(&o->def.model, x, u, jac, &o->guess[j], out);
}

void ocp_def_default(ocp_def *d)
{
    memset(d, 0, sizeof *d);
    d->stamp = DEF_STAMP;
    /* Trapezoidal: at 100 intervals its E is as close to Hermite-Simpson's at 200 as
     * Hermite-Simpson's at 100 (2.9 % and 3.0 % on average over ten cold failures, of opposite
     * sign), since the optimal controls' corners and constrained arcs take the higher order's
     * advantage away; the ghost's problem lands within 0.4 % of Hermite-Simpson's E at 100,
     * with half the nodes and a KKT system of half the rows (docs/model-notes.md, "Trapezoidal
     * by default"). */
    d->method = OCP_TRAPEZOIDAL;
    d->intervals = 100;
    d->duration_min_s = 0.5;
    d->duration_max_s = 120.0;
    d->max_iterations = 1000;
    d->tolerance = 1e-7;
    d->max_cpu_s = 60.0;
    d->exact_hessian = true;
    d->mesh_grading = 0.75;
    /* measured: E unchanged, the glide smooth, re-flight closer */
    d->control_smoothing[MODEL_COLLECTIVE] = d->control_smoothing[MODEL_CYCLIC] = 1e-5;
    d->threads = 2;
    d->convexify_mu = 1e-4;
}

void ocp_def_rate_limits(ocp_def *d, const heli_params *p)
{
    d->control_rate_max_rad_s[MODEL_COLLECTIVE] = p ? p->collective_rate_max_rad_s : 0.0;
    d->control_rate_max_rad_s[MODEL_CYCLIC] = p ? p->cyclic_rate_max_rad_s : 0.0;
}

void ocp_def_flyable(ocp_def *d, const heli_params *p)
{
    ocp_def_rate_limits(d, p);
    /* The pilot's effort. On arcs where the pitch rides a limit (the entry's -15 deg, the
     * flare's 20 deg) the cyclic is singular: E barely depends on it, and the optimum wove
     * it between its rate limits (the 600 ft hover's non-optimal path of Fig. 11: 24
     * reversals of more than 0.5 deg and 107 deg of cyclic travel from 2 to 10 s after the
     * failure; the default ghost's flare 31 deg of travel beyond its net change on its
     * pitch-limited arc). Measured over collective and cyclic weights 1e-5 to 3e-3
     * (docs/model-notes.md, "Control smoothing"): 1e-3 on the cyclic stops the weaving (2
     * reversals and 8 deg; the flare 8 deg) for E +0.6 %; the collective's 3e-4 keeps it from
     * doing the cyclic's job (with 1e-5 the 600 ft hover's optimum pulled it from 9 to 12 deg
     * after the delay to pitch the nose down) while still lowering it at once (with 1e-3 it
     * took 6 s). */
    d->control_smoothing[MODEL_COLLECTIVE] = p ? 3e-4 : 1e-5;
    d->control_smoothing[MODEL_CYCLIC] = p ? 1e-3 : 1e-5;
}

int ocp_tune_process_allocator(void)
{
#ifdef __GLIBC__
    /* Setting either switches off glibc's adaptation of both, so both are set: either alone
     * measured slower than neither. */
    if (mallopt(M_MMAP_THRESHOLD, 32 << 20) == 1 && mallopt(M_TRIM_THRESHOLD, 64 << 20) == 1)
        return 0;
#endif
    return -1;
}

static const char *const ocp_methods[] = {
    [OCP_HERMITE_SIMPSON] = "hermite-simpson", [OCP_TRAPEZOIDAL] = "trapezoidal", NULL};

const char *const *ocp_method_names(void)
{
    return ocp_methods;
}

const char *ocp_method_name(ocp_method m)
{
    return m == OCP_HERMITE_SIMPSON ? ocp_methods[OCP_HERMITE_SIMPSON]
                                    : ocp_methods[OCP_TRAPEZOIDAL];
}

const char *ocp_status_name(ocp_status s)
{
    switch (s) {
    case OCP_SUCCESS:
        return "success";
    case OCP_ACCEPTABLE:
        return "acceptable";
    case OCP_INFEASIBLE:
        return "infeasible";
    case OCP_MAX_ITERATIONS:
        return "iteration_limit";
    case OCP_RESTORATION_FAILED:
        return "restoration_failed";
    case OCP_SOLVER_ERROR:
        return "solver_error";
    case OCP_MODEL_ERROR:
        return "model_error";
    case OCP_BAD_DEFINITION:
        return "bad_definition";
    case OCP_INTERRUPTED:
        return "interrupted";
    }
    return "unknown";
}

double ocp_limit_tolerance(const heli_params *p, ocp_limit k)
{
    const double deg = 0.017453292519943295; /* pi / 180 */
    switch (k) {
    case OCP_LIMIT_BLADE_AOA:
        return 2.0 * deg;
    case OCP_LIMIT_LOAD:
        return 0.1;
    case OCP_LIMIT_ROTOR: { /* 75 % against the touchdown's 70 % for the S-58 */
        const double d = p->rotor_speed_min_ratio - p->touchdown_rotor_min_ratio;
        return (d > 0.01 ? d : 0.05) * p->rotor_speed_rad_s;
    }
    case OCP_LIMIT_PITCH_DOWN:
    case OCP_LIMIT_PITCH_UP:
        return 5.0 * deg;
    case OCP_LIMIT_WHEEL:
        return 0.25;
    case OCP_LIMIT_TOUCHDOWN_NOSE_DOWN: /* beyond -5 deg the S-58 noses over */
        return p->touchdown_pitch_min_rad < -0.1 * deg ? -p->touchdown_pitch_min_rad : 5.0 * deg;
    case OCP_LIMIT_TOUCHDOWN_NOSE_UP: /* beyond 12 deg its tail strikes */
        return p->touchdown_pitch_max_rad > 0.1 * deg ? p->touchdown_pitch_max_rad : 5.0 * deg;
    case OCP_LIMITS:
        break;
    }
    return 1.0;
}

const char *ocp_limit_name(ocp_limit k)
{
    static const char *const names[OCP_LIMITS] = {
        [OCP_LIMIT_BLADE_AOA] = "blade angle of attack",
        [OCP_LIMIT_LOAD] = "load factor",
        [OCP_LIMIT_ROTOR] = "rotor speed",
        [OCP_LIMIT_PITCH_DOWN] = "nose-down pitch",
        [OCP_LIMIT_PITCH_UP] = "nose-up pitch",
        [OCP_LIMIT_WHEEL] = "a wheel below the ground",
        [OCP_LIMIT_TOUCHDOWN_NOSE_DOWN] = "touchdown nose down",
        [OCP_LIMIT_TOUCHDOWN_NOSE_UP] = "touchdown nose up",
    };
    return k >= 0 && k < OCP_LIMITS ? names[k] : "unknown";
}

const ocp_def *ocp_get_def(const ocp *o)
{
    return &o->def;
}

/* ---- node evaluation with caching ---- */

/* What the per-node loops need; each node writes only its own slots (parallel.h). */
typedef struct node_job {
    ocp *o;
    const double *y;
    bool jac;
    const double *w;      /* the Hessian's output weights, NODE_NOUT per node */
    const double *tw;     /* the duration coupling's weights, likewise */
    const double *lambda; /* IPOPT's multipliers (the wheel rows' curvature) */
    const double *rate_t; /* the rate rows' curvature: (u_k, T) per node and control, then
                             (T, T) per node (M NODE_NU, then M), scaled variables */
} node_job;

static int node_job_eval(void *ctx, int j)
{
    const node_job *jb = ctx;
    return ocp_node(jb->o, jb->y, j, jb->jac, &jb->o->nodes[j]) != MODEL_OK;
}

static bool ocp_eval_nodes(ocp *o, const double *y, bool jac)
{
    if (o->have_jac || (o->have_vals && !jac)) return true;
    node_job jb = {.o = o, .y = y, .jac = jac};
    /* Values alone cost a fifth of the derivatives: not worth a thread. */
    if (parallel_for(o->M, jac ? o->def.threads : 1, node_job_eval, &jb)) return false;
    o->have_vals = true;
    o->have_jac = jac;
    return true;
}

static void ocp_new_x(ocp *o, Bool new_x)
{
    if (new_x) o->have_vals = o->have_jac = false;
}

/* ---- IPOPT callbacks ---- */

/* The touchdown ellipse E (Eq. 19) of a point. */
static double ocp_ellipse(const ocp *o, const double *y)
{
    const int jn = o->M - 1;
    const double u = o->sx[NODE_U] * y[var_x(o, jn, NODE_U)];
    const double w = o->sx[NODE_W] * y[var_x(o, jn, NODE_W)];
    const double us = o->def.u_limit_mps, ws = o->def.w_limit_mps;
    return (u / us) * (u / us) + (w / ws) * (w / ws);
}

/* The control-smoothing term rho sum_j sum_k (y_{j+1,k} - y_{j,k})^2 / (T dtau_j), i.e.
 * rho times the integral of the scaled control rate squared: Hermite-Simpson's mesh and
 * midpoint controls otherwise chatter on arcs where the pitch rides its limit (the controls are
 * nearly singular there). */
/* The smoothing weights: the largest, and each control's relative to it (1 for the largest, so
 * that equal weights give the same arithmetic as one weight). Returns the largest. */
static double ocp_smoothing_weights(const ocp *o, double rel[NODE_NU])
{
    const double *rho = o->def.control_smoothing;
    const double top = fmax(rho[0], rho[1]);
    for (int k = 0; k < NODE_NU; k++) rel[k] = top > 0.0 ? rho[k] / top : 0.0;
    return top;
}

static double ocp_smoothing(const ocp *o, const double *y)
{
    double rel[NODE_NU];
    const double rho = ocp_smoothing_weights(o, rel);
    if (rho <= 0.0) return 0.0;
    const double T = OCP_SCALE_T * y[var_t()];
    double sum = 0.0;
    for (int j = 0; j + 1 < o->M; j++)
        for (int k = 0; k < NODE_NU; k++) {
            const double d = y[var_u(o, j + 1, k)] - y[var_u(o, j, k)];
            sum += rel[k] * (d * d / node_dtau(o, j));
        }
    return rho * sum / T;
}

/* The elastic form's costs: each excess over its tolerance (its variable) y, as y + q y^2 (see
 * OCP_ELASTIC_QUAD), summed. */
static double ocp_limits_cost(const ocp *o, const double *y)
{
    double c = 0.0;
    for (int k = 0; k < o->n_elastic; k++) {
        const double v = y[var_e(o, k)];
        c += v + OCP_ELASTIC_QUAD * v * v;
    }
    return c;
}

static Bool cb_f(Index n, Number *y, Bool new_x, Number *obj, UserDataPtr ud)
{
    ocp *o = ud;
    (void)n;
    ocp_new_x(o, new_x);
    *obj = ocp_ellipse(o, y) + ocp_smoothing(o, y) + ocp_limits_cost(o, y);
    return TRUE;
}

static Bool cb_grad_f(Index n, Number *y, Bool new_x, Number *grad, UserDataPtr ud)
{
    ocp *o = ud;
    ocp_new_x(o, new_x);
    memset(grad, 0, (size_t)n * sizeof *grad);
    const int jn = o->M - 1;
    const double u = o->sx[NODE_U] * y[var_x(o, jn, NODE_U)];
    const double w = o->sx[NODE_W] * y[var_x(o, jn, NODE_W)];
    const double us = o->def.u_limit_mps, ws = o->def.w_limit_mps;
    grad[var_x(o, jn, NODE_U)] = 2.0 * u / (us * us) * o->sx[NODE_U];
    grad[var_x(o, jn, NODE_W)] = 2.0 * w / (ws * ws) * o->sx[NODE_W];
    for (int k = 0; k < o->n_elastic; k++)
        grad[var_e(o, k)] = 1.0 + 2.0 * OCP_ELASTIC_QUAD * y[var_e(o, k)];
    double rel[NODE_NU];
    const double rho = ocp_smoothing_weights(o, rel);
    if (rho > 0.0) {
        const double T = OCP_SCALE_T * y[var_t()];
        double sum = 0.0;
        for (int j = 0; j + 1 < o->M; j++)
            for (int k = 0; k < NODE_NU; k++) {
                const double d = y[var_u(o, j + 1, k)] - y[var_u(o, j, k)], dt = node_dtau(o, j);
                const double rk = o->def.control_smoothing[k];
                grad[var_u(o, j + 1, k)] += 2.0 * rk * d / (T * dt);
                grad[var_u(o, j, k)] -= 2.0 * rk * d / (T * dt);
                sum += rel[k] * (d * d / dt);
            }
        grad[var_t()] += -rho * sum / (T * T) * OCP_SCALE_T;
    }
    return TRUE;
}

static Bool cb_g(Index n, Number *y, Bool new_x, Index m, Number *g, UserDataPtr ud)
{
    ocp *o = ud;
    (void)n;
    (void)m;
    ocp_new_x(o, new_x);
    if (!ocp_eval_nodes(o, y, false)) return FALSE;
    ocp_rows_values(o, y, g);
    return TRUE;
}

/* The Jacobian's structure and values in one traversal, so the two always agree. */
static void ocp_jacobian(ocp *o, const double *y, int *rows, int *cols, double *vals)
{
    ocp_jac J = {.rows = rows, .cols = cols, .vals = vals};
    ocp_rows_jacobian(o, y, &J);
    o->nnz = J.e;
}

static Bool cb_jac_g(Index n, Number *y, Bool new_x, Index m, Index nele, Index *irow, Index *jcol,
                     Number *vals, UserDataPtr ud)
{
    ocp *o = ud;
    (void)n;
    (void)m;
    (void)nele;
    if (!vals) {
        memcpy(irow, o->jrow, (size_t)o->nnz * sizeof *irow);
        memcpy(jcol, o->jcol, (size_t)o->nnz * sizeof *jcol);
        return TRUE;
    }
    ocp_new_x(o, new_x);
    if (!ocp_eval_nodes(o, y, true)) return FALSE;
    ocp_jacobian(o, y, NULL, NULL, vals);
    return TRUE;
}

/* The Lagrangian's Hessian (lower triangle): per node the weighted second derivatives of its
 * outputs, the duration's coupling with every node (its defect terms are linear in T), and the
 * objective's diagonal at the last node. Structure and values in one traversal. */
static int node_job_hessian(void *ctx, int j)
{
    const node_job *jb = ctx;
    ocp *o = jb->o;
    double x[NODE_NX_MAX], u[NODE_NU];
    ocp_unscale(o, jb->y, j, x, u);
    const double *w = jb->w + j * NODE_NOUT;
    const model_status hs =
        o->v_var ? node_hessian_v(&o->def.model, x, u, ocp_v(o, jb->y, j), w, o->hess[j])
                 : node_hessian(&o->def.model, x, u, w, &o->guess[j], &o->nodes[j], o->hess[j]);
    if (hs != MODEL_OK) return 1;
    double(*hn)[NODE_NIN] = o->hess[j];
    ocp_rows_node_curvature(o, jb->y, jb->lambda, j, hn); /* e.g. the wheels' in the pitch */
    /* In scaled variables, with the duration: its defect terms are linear in T, so its column
     * is the outputs' Jacobian weighted by tw and its own curvature here is zero. */
    const int nb = o->nb;
    double(*a)[OCP_BLK] = o->blk[j];
    for (int r = 0; r < nb; r++) {
        const double sr = ocp_vscale(o, r);
        for (int c = 0; c < nb; c++)
            a[r][c] = hn[ocp_hcol(o, r)][ocp_hcol(o, c)] * sr * ocp_vscale(o, c);
        double v = 0.0;
        for (int k = 0; k < o->nx; k++)
            v += jb->tw[j * NODE_NOUT + k] * o->nodes[j].jac[k][ocp_hcol(o, r)];
        a[r][nb] = a[nb][r] = v * sr;
    }
    a[nb][nb] = 0.0;
    if (jb->rate_t) {
        for (int k = 0; k < NODE_NU; k++) {
            a[o->nx + k][nb] += jb->rate_t[j * NODE_NU + k];
            a[nb][o->nx + k] = a[o->nx + k][nb];
        }
        a[nb][nb] = jb->rate_t[o->M * NODE_NU + j];
    }
    /* Why convexify: far from the optimum the Lagrangian's Hessian is indefinite on the
     * constraints' null space, and IPOPT's remedy is delta I on the whole Hessian, found by
     * refactorising (two factorisations an iteration) and large enough (up to 1e4 in the first
     * forty iterations of the ghost's cold solve) to damp every direction into steps of a few
     * percent. The nearest positive definite block removes only each node's own negative
     * curvature and keeps the rest exact, so the KKT matrix has the right inertia at the first
     * factorisation and the steps are long. Near the optimum the exact Hessian's fast local
     * convergence is worth its corrections: convexified all the way, the dual infeasibility
     * shrank only linearly (8 % an iteration). Measured over ten cold failures (50-1000 ft,
     * 0-100 kt) at 100 intervals: the ghost's problem 1120 iterations in all as exact, 772 so;
     * the paper's 1644 and 1040; the default landing 103 and 83, the ghost's 90 and 59, with
     * E the same to 4 figures for the ghost and spread either way by local optima (within
     * 3 %) for the paper's chattering one. Warm starts (barrier 1e-4) stay exact: convexified
     * they took 43 iterations instead of 34. */
    if (o->def.convexify_mu > 0.0 && o->mu > o->def.convexify_mu) {
        double flat[OCP_BLK * OCP_BLK];
        for (int r = 0; r <= nb; r++)
            for (int c = 0; c <= nb; c++) flat[r * (nb + 1) + c] = a[r][c];
        if (psd_project(nb + 1, flat, OCP_CONVEX_FLOOR) < 0) return 1;
        for (int r = 0; r <= nb; r++)
            for (int c = 0; c <= nb; c++) a[r][c] = flat[r * (nb + 1) + c];
    }
    return 0;
}

static bool ocp_hessian(ocp *o, const double *y, double obj_factor, const double *lambda, int *rows,
                        int *cols, double *vals)
{
    const int nb = o->nb;
    double *w = NULL, *tw = NULL, *rate_t = NULL;
    if (vals) {
        const bool rated = ocp_rows_control_duration(o);
        w = calloc((size_t)o->M * NODE_NOUT, sizeof *w);
        tw = calloc((size_t)o->M * NODE_NOUT, sizeof *tw);
        if (rated) rate_t = calloc((size_t)o->M * (NODE_NU + 1), sizeof *rate_t);
        if (!w || !tw || (rated && !rate_t)) {
            free(w);
            free(tw);
            free(rate_t);
            return false;
        }
        ocp_hess_weights hw = {.w = w, .tw = tw, .rate_t = rate_t};
        ocp_rows_weights(o, y, lambda, &hw);
    }
    int e = 0;
    bool ok = true;
    if (vals) {
        node_job jb = {.o = o, .y = y, .w = w, .tw = tw, .lambda = lambda, .rate_t = rate_t};
        ok = parallel_for(o->M, o->def.threads, node_job_hessian, &jb) == 0;
    }
    free(rate_t);
    double sc[NODE_NIN]; /* the node variables' scales, the same at every node */
    for (int b = 0; b < nb; b++) sc[b] = ocp_vscale(o, b);
    double tt_val = 0.0; /* the (T, T) entry */
    for (int j = 0; j < o->M && ok; j++) {
        double(*blk)[OCP_BLK] = o->blk[j]; /* this call's scratch, computed above */
        const int base = 1 + j * nb;
        if (vals) tt_val += blk[nb][nb];
        for (int a = 0; a < nb; a++)
            for (int b = 0; b <= a; b++) {
                if (rows) {
                    rows[e] = base + a;
                    cols[e] = base + b;
                    if (a == b && o->hdiag) o->hdiag[base + a] = e;
                }
                if (vals) {
                    double v = blk[a][b];
                    if (j == o->M - 1 && a == b && (a == NODE_U || a == NODE_W)) {
                        const double lim = a == NODE_U ? o->def.u_limit_mps : o->def.w_limit_mps;
                        v += obj_factor * 2.0 * sc[a] * sc[a] / (lim * lim);
                    }
                    vals[e] = v;
                }
                e++;
            }
        for (int b = 0; b < nb; b++) {
            if (rows) {
                rows[e] = base + b;
                cols[e] = var_t();
                if (o->htcol) o->htcol[base + b] = e;
            }
            if (vals) vals[e] = blk[b][nb];
            e++;
        }
    }
    /* The control-smoothing term: its pairs of neighbouring controls, their coupling with the
     * duration, and the duration's own curvature. */
    double rel[NODE_NU];
    const double rho = ocp_smoothing_weights(o, rel);
    if (rho > 0.0) {
        const double T = y ? OCP_SCALE_T * y[var_t()] : 1.0;
        double tt = 0.0;
        for (int j = 0; j + 1 < o->M; j++)
            for (int k = 0; k < NODE_NU; k++) {
                const int a = var_u(o, j, k), b = var_u(o, j + 1, k);
                const double dt = node_dtau(o, j);
                const double d = y ? y[b] - y[a] : 0.0;
                const double rk = o->def.control_smoothing[k];
                const double c = obj_factor * 2.0 * rk / (T * dt);
                if (rows) {
                    rows[e] = b;
                    cols[e] = a;
                }
                if (vals) vals[e] = -c;
                e++;
                if (vals) {
                    /* diagonals live in the node blocks: add there */
                    vals[o->hdiag[a]] += c;
                    vals[o->hdiag[b]] += c;
                    vals[o->htcol[a]] += obj_factor * 2.0 * rk * d / (T * T * dt) * OCP_SCALE_T;
                    vals[o->htcol[b]] -= obj_factor * 2.0 * rk * d / (T * T * dt) * OCP_SCALE_T;
                    tt += rel[k] * (d * d / dt);
                }
            }
        tt_val += obj_factor * 2.0 * rho * tt / (T * T * T) * OCP_SCALE_T * OCP_SCALE_T;
    }
    /* The rows' curvature in the duration alone (the prescribed collective's). */
    if (vals) ocp_rows_duration_curvature(o, y, lambda, &tt_val);
    if (rho > 0.0 || o->def.convexify_mu > 0.0 || ocp_rows_duration_curved(o)) {
        if (rows) {
            rows[e] = var_t();
            cols[e] = var_t();
        }
        if (vals) vals[e] = tt_val;
        e++;
    }
    for (int k = 0; k < o->n_elastic; k++) { /* the elastic costs' own curvature */
        if (rows) {
            rows[e] = var_e(o, k);
            cols[e] = var_e(o, k);
        }
        if (vals) vals[e] = obj_factor * 2.0 * OCP_ELASTIC_QUAD;
        e++;
    }
    free(w);
    free(tw);
    o->nnz_h = e;
    return ok;
}

static Bool cb_h(Index n, Number *y, Bool new_x, Number obj_factor, Index m, Number *lambda,
                 Bool new_lambda, Index nele, Index *irow, Index *jcol, Number *vals,
                 UserDataPtr ud)
{
    ocp *o = ud;
    (void)n, (void)m, (void)new_lambda, (void)nele;
    if (!vals) {
        memcpy(irow, o->hrow, (size_t)o->nnz_h * sizeof *irow);
        memcpy(jcol, o->hcol, (size_t)o->nnz_h * sizeof *jcol);
        return TRUE;
    }
    ocp_new_x(o, new_x);
    if (!ocp_eval_nodes(o, y, true)) return FALSE;
    return ocp_hessian(o, y, obj_factor, lambda, NULL, NULL, vals) ? TRUE : FALSE;
}

static Bool cb_iter(Index alg_mod, Index iter, Number obj, Number inf_pr, Number inf_du, Number mu,
                    Number d_norm, Number reg, Number alpha_du, Number alpha_pr, Index ls,
                    UserDataPtr ud)
{
    (void)obj, (void)inf_pr, (void)inf_du, (void)d_norm, (void)reg;
    (void)alpha_du, (void)alpha_pr, (void)ls;
    ocp *o = ud;
    o->iterations = iter;
    const double mu_before = o->mu;
    o->mu = mu;
    if (o->interrupt && o->interrupt(o->interrupt_ctx)) {
        o->interrupted = true;
        return FALSE;
    }
    if (o->stop_restoration_now && alg_mod == 1) { /* 1: the restoration phase */
        o->stopped_at_restoration = true;
        return FALSE;
    }
    /* IPOPT's obj and inf_pr here are the unscaled objective (E, the limits' costs and the
     * smoothing term: at least E and the costs) and the largest constraint violation. */
    const bool long_enough =
        iter >= o->stop_below_min_iterations ||
        (o->stop_below_after_s > 0.0 && clock_monotonic_s() - o->solve_t0 >= o->stop_below_after_s);
    if (o->stop_below_e > 0.0 && alg_mod == 0 && long_enough && inf_pr <= o->stop_below_viol &&
        obj <= o->stop_below_e) {
        o->stopped_below = true;
        return FALSE;
    }
    /* A barrier just lowered: the subproblem of mu_before is solved, its objective above the
     * local optimum by about the gap (ocp_set_stop_above). */
    if (o->stop_above_e > 0.0 && alg_mod == 0 && mu < 0.999 * mu_before &&
        inf_pr <= o->stop_above_viol && obj - o->barrier_sides * mu_before > o->stop_above_e) {
        o->gap_mu = mu_before;
        o->stopped_above = true;
        return FALSE;
    }
    if (o->soft_limit > 0 && iter >= o->soft_limit &&
        !(inf_pr <= o->closing_viol && inf_du <= o->closing_dual)) {
        o->stopped_soft = true;
        return FALSE;
    }
    return TRUE;
}

/* ---- construction ---- */

static void ocp_bounds(ocp *o)
{
    const heli_params *p = &o->def.model.p;
    const int nx = o->nx;
    const bool rigid = o->def.model.opts.dyn == MODEL_DYN_RIGID;
    o->yl[var_t()] = o->def.duration_min_s / OCP_SCALE_T;
    o->yu[var_t()] = o->def.duration_max_s / OCP_SCALE_T;
    for (int j = 0; j < o->M; j++) {
        double lo[NODE_NX_MAX], hi[NODE_NX_MAX];
        lo[NODE_Z] = -OCP_INF;                               /* the variable is z - h0 */
        hi[NODE_Z] = o->def.wheel_clearance ? OCP_INF : 0.0; /* the paper's z <= h0; else the
                                                                 wheel rows */
        lo[NODE_U] = -20.0;
        hi[NODE_U] = 120.0;
        lo[NODE_W] = -60.0;
        hi[NODE_W] = 80.0;
        const int io = node_index(&o->def.model, NODE_OMEGA);
        if (rigid) {
            lo[NODE_PITCH] = p->pitch_min_rad;
            hi[NODE_PITCH] = p->pitch_max_rad;
            lo[NODE_Q] = -2.0;
            hi[NODE_Q] = 2.0;
        }
        lo[io] = p->rotor_speed_min_ratio * p->rotor_speed_rad_s;
        hi[io] = p->rotor_speed_max_ratio * p->rotor_speed_rad_s;
        if (o->n_elastic) { /* the limits are rows; these bounds keep the model's envelope */
            lo[io] = OCP_ELASTIC_ROTOR_FLOOR * p->rotor_speed_rad_s;
            lo[NODE_PITCH] = -OCP_ELASTIC_PITCH_RAD;
            hi[NODE_PITCH] = OCP_ELASTIC_PITCH_RAD;
        }
        if (j == 0) /* fixed by the start constraints instead */
            for (int c = 0; c < nx; c++) lo[c] = -OCP_INF, hi[c] = OCP_INF;
        if (j == o->M - 1) {
            lo[NODE_Z] = hi[NODE_Z] = 0.0; /* the touchdown, z(t_f) = h0 */
            lo[NODE_U] = 0.0;
            if (rigid && !o->n_elastic) lo[NODE_PITCH] = hi[NODE_PITCH] = 0.0;
        }
        for (int c = 0; c < nx; c++) {
            o->yl[var_x(o, j, c)] = lo[c] <= -OCP_INF ? -OCP_INF : lo[c] / o->sx[c];
            o->yu[var_x(o, j, c)] = hi[c] >= OCP_INF ? OCP_INF : hi[c] / o->sx[c];
        }
        if (o->v_var) {
            o->yl[var_v(o, j)] = OCP_V_MIN / OCP_SCALE_V;
            o->yu[var_v(o, j)] = 0.6 / OCP_SCALE_V;
        }
        if (o->def.n_prescribed > 0) {
            /* The prescribed rows hold the collective on the pilot's history, inside the
             * rigging; a bound as well would make the two dependent wherever the pilot has the
             * lever on its stop (degenerate for IPOPT: 322 iterations instead of about 100). */
            o->yl[var_u(o, j, 0)] = -OCP_INF;
            o->yu[var_u(o, j, 0)] = OCP_INF;
        } else {
            o->yl[var_u(o, j, 0)] = p->collective_min_rad / OCP_SCALE_U;
            o->yu[var_u(o, j, 0)] = p->collective_max_rad / OCP_SCALE_U;
        }
        if (rigid) {
            o->yl[var_u(o, j, 1)] = p->cyclic_min_rad / OCP_SCALE_U;
            o->yu[var_u(o, j, 1)] = p->cyclic_max_rad / OCP_SCALE_U;
        } else {
            /* The fuselage is along the shaft: Theta = phi + i_s inside the pitch range. */
            double plo = p->pitch_min_rad - p->shaft_tilt_rad,
                   phi = p->pitch_max_rad - p->shaft_tilt_rad;
            if (j == o->M - 1) plo = phi = -p->shaft_tilt_rad;
            o->yl[var_u(o, j, 1)] = plo / OCP_SCALE_U;
            o->yu[var_u(o, j, 1)] = phi / OCP_SCALE_U;
        }
    }
    for (int k = 0; k < o->n_elastic; k++) { /* the wheels' only with their rows */
        o->yl[var_e(o, k)] = 0.0;
        o->yu[var_e(o, k)] = k == OCP_LIMIT_WHEEL && !o->def.wheel_clearance ? 0.0 : OCP_INF;
    }
    ocp_rows_bounds(o);
}

static void ocp_free_arrays(ocp *o)
{
    free(o->y);
    free(o->mult_g);
    free(o->ck);
    free(o->mult_l);
    free(o->mult_u);
    free(o->g);
    free(o->yl);
    free(o->yu);
    free(o->gl);
    free(o->gu);
    free(o->yl0);
    free(o->yu0);
    free(o->gl0);
    free(o->gu0);
    free(o->jrow);
    free(o->jcol);
    free(o->hrow);
    free(o->hcol);
    free(o->hdiag);
    free(o->htcol);
    free(o->nodes);
    free(o->guess);
    free(o->hess);
    free(o->blk);
}

/* IPOPT's problem with the bounds now in yl, yu, gl, gu (it copies them) and the options that
 * do not change from solve to solve. Returns 0 or -1. */
static int ocp_make_ipopt(ocp *o)
{
    const ocp_def *def = &o->def;
    if (o->prob) FreeIpoptProblem(o->prob);
    o->prob = CreateIpoptProblem(o->n, o->yl, o->yu, o->m, o->gl, o->gu, o->nnz,
                                 def->exact_hessian ? o->nnz_h : 0, 0, cb_f, cb_g, cb_grad_f,
                                 cb_jac_g, cb_h);
    if (!o->prob) return -1;
    SetIntermediateCallback(o->prob, cb_iter);
    AddIpoptStrOption(o->prob, "option_file_name", "");
    AddIpoptStrOption(o->prob, "sb", "yes");
    AddIpoptIntOption(o->prob, "print_level", def->print_level);
    AddIpoptStrOption(o->prob, "hessian_approximation",
                      def->exact_hessian ? "exact" : "limited-memory");
    /* Monotone: the adaptive strategy was measured to raise mu and stall in inertia correction
     * on the landing problem at 100 intervals, where monotone converged every time. */
    AddIpoptStrOption(o->prob, "mu_strategy", "monotone");
    /* Always regularise the constraints' linearisation a little (delta_c = 1e-8 mu^(1/4)), not
     * only when MUMPS reports the KKT matrix singular: on the way to some optima the Jacobian is
     * nearly rank-deficient without being singular, and IPOPT then raised the Hessian's
     * regularisation to 1e10 through many refactorisations. Measured at 100 intervals over ten
     * failures (50-1000 ft, 0-100 kt): cold solves 24 s in all instead of 81 s (the worst 5.8 s
     * instead of 37 s), the same iterations; the H-V diagram 7.1 s instead of 9.3 s. */
    AddIpoptStrOption(o->prob, "perturb_always_cd", "yes");
    if (def->fast_steps) AddIpoptStrOption(o->prob, "fast_step_computation", "yes");
    AddIpoptNumOption(o->prob, "tol", def->tolerance);
    /* The acceptable stop: ocp_solve sets it for each solve. */
    AddIpoptNumOption(o->prob, "max_cpu_time", def->max_cpu_s);
    if (def->output_file[0]) {
        OpenIpoptOutputFile(o->prob, o->def.output_file,
                            def->print_level > 0 ? def->print_level : 5);
    }
    if (def->derivative_test) {
        AddIpoptStrOption(o->prob, "derivative_test",
                          def->exact_hessian ? "second-order" : "first-order");
        AddIpoptNumOption(o->prob, "derivative_test_tol", 1e-4);
        AddIpoptNumOption(o->prob, "derivative_test_perturbation", 1e-7);
        /* Check at the starting point itself: the default random shift of up to 10 scaled
         * units lands far outside the model's domain (rotor stopped, reversed flow). */
        AddIpoptNumOption(o->prob, "point_perturbation_radius", 0.0);
    }
    return 0;
}

ocp *ocp_create(const ocp_def *def, char *err, size_t err_size)
{
    if (def->stamp != DEF_STAMP) {
        snprintf(err, err_size, "the ocp_def was not filled by ocp_def_default");
        return NULL;
    }
    if (def->intervals < 4 || def->intervals > 2000) {
        snprintf(err, err_size, "intervals %d outside 4 to 2000", def->intervals);
        return NULL;
    }
    if (!(def->height_loss_m > 0.0) || !(def->u_limit_mps > 0.0) || !(def->w_limit_mps > 0.0)) {
        snprintf(err, err_size, "the height and both touchdown limits must be positive");
        return NULL;
    }
    if (!(def->duration_min_s > 0.0 && def->duration_max_s > def->duration_min_s)) {
        snprintf(err, err_size, "duration bounds %g to %g s are not increasing",
                 def->duration_min_s, def->duration_max_s);
        return NULL;
    }
    for (int k = 0; k < NODE_NU; k++)
        if (!(def->control_rate_max_rad_s[k] >= 0.0 && isfinite(def->control_rate_max_rad_s[k]))) {
            snprintf(err, err_size, "control rate limit %g rad/s is not 0 (none) or positive",
                     def->control_rate_max_rad_s[k]);
            return NULL;
        }
    if (!(def->convexify_mu >= 0.0 && def->convexify_mu <= 1.0)) {
        snprintf(err, err_size, "convexify_mu %g is outside 0 to 1", def->convexify_mu);
        return NULL;
    }
    if (def->threads < 1 || def->threads > 8) {
        snprintf(err, err_size, "threads %d is outside 1 to 8", def->threads);
        return NULL;
    }
    if (def->n_prescribed < 0 || def->n_prescribed > OCP_PRESCRIBED_MAX) {
        snprintf(err, err_size, "prescribed collective has %d points (at most %d)",
                 def->n_prescribed, OCP_PRESCRIBED_MAX);
        return NULL;
    }
    for (int i = 1; i < def->n_prescribed; i++)
        if (!(def->prescribed_t_s[i] > def->prescribed_t_s[i - 1])) {
            snprintf(err, err_size, "prescribed collective times must increase");
            return NULL;
        }
    ocp *o = calloc(1, sizeof *o);
    if (!o) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    o->def = *def;
    ocp_rows_prescribed_slopes(o);
    o->def.model.opts.smooth = true;
    const model *m = &o->def.model;
    o->nx = node_nx(m);
    o->v_var = m->opts.aero == MODEL_AERO_MODIFIED;
    o->nb = o->nx + NODE_NU + (o->v_var ? 1 : 0);
    o->N = def->intervals;
    o->M = def->method == OCP_HERMITE_SIMPSON ? 2 * o->N + 1 : o->N + 1;
    if (def->elastic && m->opts.dyn == MODEL_DYN_RIGID) {
        o->n_elastic = OCP_LIMITS;
        for (int k = 0; k < OCP_LIMITS; k++) o->tol[k] = ocp_limit_tolerance(&m->p, k);
    }
    o->n = 1 + o->M * o->nb + o->n_elastic;
    heli_contact gear[HELI_CONTACTS_MAX];
    o->ng = heli_gear_contacts(&m->p, gear); /* before the rows: the wheel rows count them */
    o->m = ocp_rows_build(o);
    const double scales[6] = {OCP_SCALE_Z, 20.0, 10.0, 0.3, 0.3, m->p.rotor_speed_rad_s};
    o->h0 = def->height_loss_m;
    for (int k = 0; k < o->ng; k++) {
        o->gx[k] = gear[k].x_m;
        o->gz[k] = gear[k].z_m;
        o->gr[k] = gear[k].radius_m;
    }
    o->gh = fmax(o->gz[0] + o->gr[0], o->gz[1] + o->gr[1]);
    if (m->opts.dyn == MODEL_DYN_RIGID) {
        memcpy(o->sx, scales, sizeof o->sx);
    } else {
        o->sx[0] = scales[0];
        o->sx[1] = scales[1];
        o->sx[2] = scales[2];
        o->sx[3] = scales[5];
    }
    const size_t n = (size_t)o->n, mm = (size_t)o->m;
    o->y = calloc(n, sizeof *o->y);
    o->mult_l = calloc(n, sizeof *o->mult_l);
    o->mult_u = calloc(n, sizeof *o->mult_u);
    o->yl = calloc(n, sizeof *o->yl);
    o->yu = calloc(n, sizeof *o->yu);
    o->mult_g = calloc(mm, sizeof *o->mult_g);
    o->ck = calloc(3 * n + mm, sizeof *o->ck);
    o->g = calloc(mm, sizeof *o->g);
    o->gl = calloc(mm, sizeof *o->gl);
    o->gu = calloc(mm, sizeof *o->gu);
    o->yl0 = calloc(n, sizeof *o->yl0);
    o->yu0 = calloc(n, sizeof *o->yu0);
    o->gl0 = calloc(mm, sizeof *o->gl0);
    o->gu0 = calloc(mm, sizeof *o->gu0);
    o->nodes = calloc((size_t)o->M, sizeof *o->nodes);
    o->guess = calloc((size_t)o->M, sizeof *o->guess);
    o->hess = calloc((size_t)o->M, sizeof *o->hess);
    o->blk = calloc((size_t)o->M, sizeof *o->blk);
    if (!o->y || !o->ck || !o->mult_l || !o->mult_u || !o->yl || !o->yu || !o->mult_g || !o->g ||
        !o->gl || !o->gu || !o->yl0 || !o->yu0 || !o->gl0 || !o->gu0 || !o->nodes || !o->guess ||
        !o->hess || !o->blk) {
        ocp_free_arrays(o);
        free(o);
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    ocp_jacobian(o, NULL, NULL, NULL, NULL); /* counts the nonzeros */
    o->jrow = calloc((size_t)o->nnz, sizeof *o->jrow);
    o->jcol = calloc((size_t)o->nnz, sizeof *o->jcol);
    if (!o->jrow || !o->jcol) {
        ocp_free_arrays(o);
        free(o);
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    ocp_jacobian(o, NULL, o->jrow, o->jcol, NULL);
    if (def->exact_hessian) {
        ocp_hessian(o, NULL, 0.0, NULL, NULL, NULL, NULL); /* counts */
        o->hrow = calloc((size_t)o->nnz_h, sizeof *o->hrow);
        o->hcol = calloc((size_t)o->nnz_h, sizeof *o->hcol);
        o->hdiag = calloc((size_t)o->n, sizeof *o->hdiag);
        o->htcol = calloc((size_t)o->n, sizeof *o->htcol);
        if (!o->hrow || !o->hcol || !o->hdiag || !o->htcol) {
            ocp_free_arrays(o);
            free(o);
            snprintf(err, err_size, "out of memory");
            return NULL;
        }
        ocp_hessian(o, NULL, 0.0, NULL, o->hrow, o->hcol, NULL);
    }
    ocp_bounds(o);
    memcpy(o->yl0, o->yl, n * sizeof *o->yl);
    memcpy(o->yu0, o->yu, n * sizeof *o->yu);
    memcpy(o->gl0, o->gl, mm * sizeof *o->gl);
    memcpy(o->gu0, o->gu, mm * sizeof *o->gu);
    o->max_iterations = def->max_iterations;
    if (ocp_make_ipopt(o)) {
        ocp_free_arrays(o);
        free(o);
        snprintf(err, err_size, "IPOPT could not create the problem");
        return NULL;
    }
    return o;
}

void ocp_destroy(ocp *o)
{
    if (!o) return;
    if (o->prob) FreeIpoptProblem(o->prob);
    ocp_free_arrays(o);
    free(o);
}

void ocp_set_height_loss(ocp *o, double h0_m)
{
    /* The stored point keeps its physical heights: a warm start begins where the last
     * solution was, with the touchdown moved (as when the ground was a constraint row). */
    for (int j = 0; j < o->M; j++) o->y[var_x(o, j, NODE_Z)] -= (h0_m - o->h0) / o->sx[NODE_Z];
    o->h0 = h0_m;
}

void ocp_set_start(ocp *o, double t_start_s, const double *x0, const double *u0)
{
    o->t_start = t_start_s;
    memcpy(o->x_start, x0, (size_t)o->nx * sizeof *x0);
    if (u0) memcpy(o->u_start, u0, sizeof o->u_start);
}

int ocp_set_guess(ocp *o, const trajectory *tr)
{
    if (!tr || tr->n < 2) return -1;
    const double t0 = tr->t_s[0], T = tr->t_s[tr->n - 1] - t0;
    if (!(T > 0.0)) return -1;
    const double Tc = fmin(fmax(T, o->def.duration_min_s), o->def.duration_max_s);
    o->y[var_t()] = Tc / OCP_SCALE_T;
    const bool rigid = o->def.model.opts.dyn == MODEL_DYN_RIGID;
    for (int j = 0; j < o->M; j++) {
        double x6[TRAJ_NX], u[2];
        trajectory_sample(tr, t0 + node_tau(o, j) * T, x6, u);
        double x[NODE_NX_MAX];
        if (rigid) {
            memcpy(x, x6, sizeof x);
        } else {
            x[0] = x6[TRAJ_Z];
            x[1] = x6[TRAJ_U];
            x[2] = x6[TRAJ_W];
            x[3] = x6[TRAJ_OMEGA];
        }
        for (int c = 0; c < o->nx; c++) {
            double v = (x[c] - ocp_xoff(o, c)) / o->sx[c];
            const int k = var_x(o, j, c);
            v = fmin(fmax(v, o->yl[k]), o->yu[k]);
            o->y[k] = v;
        }
        for (int k = 0; k < NODE_NU; k++) {
            const int idx = var_u(o, j, k);
            o->y[idx] = fmin(fmax(u[k] / OCP_SCALE_U, o->yl[idx]), o->yu[idx]);
        }
        o->guess[j] = (model_guess){0};
        if (o->v_var) { /* the consistent induced velocity at the guessed state */
            double xs[NODE_NX_MAX], us[NODE_NU];
            ocp_unscale(o, o->y, j, xs, us);
            node_eval ne;
            model_guess g = {0};
            const double v =
                node_evaluate(&o->def.model, xs, us, false, &g, &ne) == MODEL_OK ? ne.e.v : 0.05;
            o->y[var_v(o, j)] = fmin(fmax(v / OCP_SCALE_V, o->yl[var_v(o, j)]), o->yu[var_v(o, j)]);
        }
    }
    for (int k = 0; k < o->n_elastic; k++) o->y[var_e(o, k)] = 0.0;
    memset(o->mult_g, 0, (size_t)o->m * sizeof *o->mult_g);
    memset(o->mult_l, 0, (size_t)o->n * sizeof *o->mult_l);
    memset(o->mult_u, 0, (size_t)o->n * sizeof *o->mult_u);
    o->have_solution = false;
    o->have_vals = o->have_jac = false;
    return 0;
}

/* Old tau of new tau when the start moves dt later: the same time since the failure. */
typedef struct shift_map {
    double dt, T_new, T_old;
} shift_map;

static double shift_tau(void *ctx, double tau)
{
    const shift_map *m = ctx;
    return (m->dt + tau * m->T_new) / m->T_old;
}

/* Each node's induced velocity solved at its state and controls (the residual rows hold then). */
static void ocp_consistent_inflow(ocp *o)
{
    for (int j = 0; j < o->M; j++) {
        double xs[NODE_NX_MAX], us[NODE_NU];
        ocp_unscale(o, o->y, j, xs, us);
        node_eval ne;
        model_guess g = {.v = ocp_v(o, o->y, j)};
        if (node_evaluate(&o->def.model, xs, us, false, &g, &ne) != MODEL_OK) continue;
        const int k = var_v(o, j);
        o->y[k] = fmin(fmax(ne.e.v / OCP_SCALE_V, o->yl[k]), o->yu[k]);
    }
}

int ocp_shift(ocp *o, double t_start_s)
{
    if (!o->have_solution) return -1;
    const double T_old = OCP_SCALE_T * o->y[var_t()];
    /* The same start within rounding (a state in the delay: its time plus the delay left) is
     * no move. */
    double dt = t_start_s - o->t_start;
    if (dt < 0.0 && dt > -1e-9) dt = 0.0;
    const double T_new = T_old - dt;
    if (!(dt >= 0.0) || !(T_new >= o->def.duration_min_s)) return -1;
    const size_t n = (size_t)o->n, m = (size_t)o->m;
    double *taus = malloc((size_t)o->M * sizeof *taus);
    double *tmp = malloc((n > m ? n : m) * sizeof *tmp);
    if (!taus || !tmp) {
        free(taus);
        free(tmp);
        return -1;
    }
    for (int j = 0; j < o->M; j++) taus[j] = node_tau(o, j);
    shift_map sm = {.dt = dt, .T_new = T_new, .T_old = T_old};
    /* The node variables and their bound multipliers (nb per node after the duration), then
     * the rows' multipliers, each read linearly at the same time since the failure; then the
     * induced velocity made consistent with each node's state and controls (read linearly,
     * its residual rows started 1e-2 off). The elastic form's excesses (after the nodes) stay:
     * they are the whole remaining flight's. */
    double *per_var[3] = {o->y, o->mult_l, o->mult_u};
    const size_t node_vars = (size_t)o->M * (size_t)o->nb;
    for (int a = 0; a < 3; a++) {
        ocp_resample(taus, o->M, o->nb, o->nb, per_var[a] + 1, tmp + 1, shift_tau, &sm);
        memcpy(per_var[a] + 1, tmp + 1, node_vars * sizeof *tmp);
    }
    o->y[var_t()] = T_new / OCP_SCALE_T;
    if (o->v_var) ocp_consistent_inflow(o);
    ocp_rows_resample(o, o->mult_g, tmp, shift_tau, &sm);
    memcpy(o->mult_g, tmp, m * sizeof *tmp);
    free(taus);
    free(tmp);
    o->t_start = t_start_s;
    o->have_vals = o->have_jac = false;
    return 0;
}

static ocp_status ocp_map_status(int st)
{
    switch (st) {
    case Solve_Succeeded:
        return OCP_SUCCESS;
    case Solved_To_Acceptable_Level:
        return OCP_ACCEPTABLE;
    case Infeasible_Problem_Detected:
        return OCP_INFEASIBLE;
    case Maximum_Iterations_Exceeded:
    case Maximum_CpuTime_Exceeded:
        return OCP_MAX_ITERATIONS;
    case Restoration_Failed:
        return OCP_RESTORATION_FAILED;
    default:
        return OCP_SOLVER_ERROR;
    }
}

static const char *ipopt_status_text(int st)
{
    switch (st) {
    case Solve_Succeeded:
        return "optimal solution found";
    case Solved_To_Acceptable_Level:
        return "solved to the acceptable level";
    case Infeasible_Problem_Detected:
        return "the constraints are locally infeasible";
    case Search_Direction_Becomes_Too_Small:
        return "search direction became too small";
    case Diverging_Iterates:
        return "the iterates diverged";
    case User_Requested_Stop:
        return "stopped on request";
    case Feasible_Point_Found:
        return "a feasible point was found";
    case Maximum_Iterations_Exceeded:
        return "iteration limit reached";
    case Restoration_Failed:
        return "the restoration phase failed";
    case Error_In_Step_Computation:
        return "error in the step computation";
    case Maximum_CpuTime_Exceeded:
        return "time limit reached";
    case Not_Enough_Degrees_Of_Freedom:
        return "not enough degrees of freedom";
    case Invalid_Problem_Definition:
        return "invalid problem definition";
    case Invalid_Option:
        return "invalid option";
    case Invalid_Number_Detected:
        return "a non-finite number in a function or derivative";
    default:
        return "internal IPOPT error";
    }
}

bool ocp_has_solution(const ocp *o)
{
    return o->have_solution;
}

/* A start outside its limits: the relaxed limits hold for OCP_RECOVERY_HOLD_S and come back
 * linearly over recovery_s; an outward pitch rate is taken as arrested at
 * OCP_RECOVERY_PITCH_ACC (11 deg/s^2, what a few degrees of cyclic give the S-58), the rotor's
 * decay as going on over the hold; each excess gets a margin so that the start lies inside. */
#define OCP_RECOVERY_HOLD_S    0.5
#define OCP_RECOVERY_PITCH_ACC 0.2
#define OCP_RECOVERY_PITCH_RAD 0.01  /* margins: about half a degree */
#define OCP_RECOVERY_OMEGA     0.005 /* of the nominal rotor speed */
#define OCP_RECOVERY_ALPHA_RAD 0.005
#define OCP_RECOVERY_LOAD      0.02

void ocp_set_recovery(ocp *o, double recovery_s)
{
    o->recovery_s = recovery_s > 0.0 ? recovery_s : 0.0;
}

void ocp_checkpoint(ocp *o)
{
    const size_t n = (size_t)o->n, m = (size_t)o->m;
    memcpy(o->ck, o->y, n * sizeof *o->ck);
    memcpy(o->ck + n, o->mult_l, n * sizeof *o->ck);
    memcpy(o->ck + 2 * n, o->mult_u, n * sizeof *o->ck);
    memcpy(o->ck + 3 * n, o->mult_g, m * sizeof *o->ck);
    o->ck_t_start = o->t_start;
    o->ck_solution = o->have_solution;
    o->ck_have = true;
}

int ocp_restore(ocp *o)
{
    if (!o->ck_have) return -1;
    const size_t n = (size_t)o->n, m = (size_t)o->m;
    memcpy(o->y, o->ck, n * sizeof *o->ck);
    memcpy(o->mult_l, o->ck + n, n * sizeof *o->ck);
    memcpy(o->mult_u, o->ck + 2 * n, n * sizeof *o->ck);
    memcpy(o->mult_g, o->ck + 3 * n, m * sizeof *o->ck);
    o->t_start = o->ck_t_start;
    o->have_solution = o->ck_solution;
    o->have_vals = o->have_jac = false;
    return 0;
}

void ocp_set_blend_start(ocp *o, bool on)
{
    o->blend_start = on;
}

void ocp_set_stop_at_restoration(ocp *o, bool on)
{
    o->stop_at_restoration = on;
}

void ocp_set_stop_above(ocp *o, double e_min, double max_violation)
{
    o->stop_above_e = e_min;
    o->stop_above_viol = max_violation;
}

void ocp_set_interrupt(ocp *o, bool (*fn)(void *ctx), void *ctx)
{
    o->interrupt = fn;
    o->interrupt_ctx = ctx;
}

void ocp_set_closing(ocp *o, int max_iterations, double max_violation, double max_dual)
{
    o->closing_iterations = max_iterations;
    o->closing_viol = max_violation;
    o->closing_dual = max_dual;
}

/* The bounds and inequality sides IPOPT keeps a barrier term for (a fixed variable or an
 * equality row has none). */
static int ocp_count_barrier_sides(const ocp *o)
{
    int k = 0;
    for (int i = 0; i < o->n; i++)
        if (o->yl[i] < o->yu[i]) k += (o->yl[i] > -0.5 * OCP_INF) + (o->yu[i] < 0.5 * OCP_INF);
    for (int i = 0; i < o->m; i++)
        if (o->gl[i] < o->gu[i]) k += (o->gl[i] > -0.5 * OCP_INF) + (o->gu[i] < 0.5 * OCP_INF);
    return k;
}

void ocp_set_stop_below_after(ocp *o, double seconds)
{
    o->stop_below_after_s = seconds;
}

void ocp_set_stop_below(ocp *o, double e_max, double max_violation, int min_iterations)
{
    o->stop_below_e = e_max;
    o->stop_below_viol = max_violation;
    o->stop_below_min_iterations = min_iterations;
}

void ocp_set_max_iterations(ocp *o, int max_iterations)
{
    o->max_iterations = max_iterations > 0 ? max_iterations : o->def.max_iterations;
}

void ocp_set_acceptable(ocp *o, int iterations, double tol, double constr_viol_tol)
{
    o->acceptable_iterations = iterations > 0 ? iterations : 0;
    o->acceptable_tol = tol;
    o->acceptable_constr_viol_tol = constr_viol_tol;
}

/* The bounds for the next solve: the limits, relaxed where the start lies outside them
 * (ocp_set_recovery); IPOPT's problem made again when they differ from its own. Returns 0 or
 * -1 (IPOPT could not make the problem). */
static int ocp_apply_recovery(ocp *o)
{
    const size_t n = (size_t)o->n, m = (size_t)o->m;
    memcpy(o->yl, o->yl0, n * sizeof *o->yl);
    memcpy(o->yu, o->yu0, n * sizeof *o->yu);
    memcpy(o->gl, o->gl0, m * sizeof *o->gl);
    memcpy(o->gu, o->gu0, m * sizeof *o->gu);
    bool relax = false;
    node_eval ne;
    model_guess g0 = {0};
    double *w = o->recovery_s > 0.0 ? malloc((size_t)o->M * sizeof *w) : NULL;
    if (w && node_evaluate(&o->def.model, o->x_start, o->u_start, false, &g0, &ne) == MODEL_OK) {
        const heli_params *p = &o->def.model.p;
        const double T = OCP_SCALE_T * o->y[var_t()];
        for (int j = 0; j < o->M; j++) {
            const double t = node_tau(o, j) * T - OCP_RECOVERY_HOLD_S;
            w[j] = t <= 0.0 ? 1.0 : fmax(0.0, 1.0 - t / o->recovery_s);
        }
        /* The states' boxes: pitch (rigid body) and rotor speed, between the start and the
         * touchdown (whose bounds stay). */
        double lo_e[NODE_NX_MAX] = {0}, hi_e[NODE_NX_MAX] = {0};
        const int io = node_index(&o->def.model, NODE_OMEGA);
        if (o->def.model.opts.dyn == MODEL_DYN_RIGID) {
            const double th = o->x_start[NODE_PITCH], q = o->x_start[NODE_Q];
            const double stop = q * fabs(q) / (2.0 * OCP_RECOVERY_PITCH_ACC);
            lo_e[NODE_PITCH] =
                fmax(0.0, p->pitch_min_rad + OCP_RECOVERY_PITCH_RAD - (th + fmin(stop, 0.0)));
            hi_e[NODE_PITCH] =
                fmax(0.0, th + fmax(stop, 0.0) - (p->pitch_max_rad - OCP_RECOVERY_PITCH_RAD));
        }
        const double om = o->x_start[io], dom = ne.out[io], om0 = p->rotor_speed_rad_s;
        lo_e[io] = fmax(0.0, p->rotor_speed_min_ratio * om0 + OCP_RECOVERY_OMEGA * om0 -
                                 (om + fmin(dom, 0.0) * OCP_RECOVERY_HOLD_S));
        hi_e[io] = fmax(0.0, om + fmax(dom, 0.0) * OCP_RECOVERY_HOLD_S -
                                 (p->rotor_speed_max_ratio * om0 - OCP_RECOVERY_OMEGA * om0));
        /* The path rows: blade angle of attack and load factor; in the elastic form the pitch
         * attitude's and the rotor speed's floor are rows too, and their variables' bounds (the
         * model's envelope) are relaxed only by what the start exceeds of those. */
        const double n0 = 1.0 - ne.out[NODE_OUT_DW] / HELI_G_MPS2;
        ocp_recovery rc = {
            .weight = w,
            .alpha_excess_rad =
                fmax(0.0, ne.out[NODE_OUT_ALPHA_E] - p->blade_aoa_max_rad + OCP_RECOVERY_ALPHA_RAD),
            .load_excess = fmax(0.0, n0 - p->load_factor_max + OCP_RECOVERY_LOAD)};
        if (o->n_elastic) {
            rc.pitch_down_excess_rad = lo_e[NODE_PITCH];
            rc.pitch_up_excess_rad = hi_e[NODE_PITCH];
            rc.rotor_excess_rad_s = lo_e[io];
            const double pb = OCP_ELASTIC_PITCH_RAD, fb = OCP_ELASTIC_ROTOR_FLOOR * om0;
            lo_e[NODE_PITCH] = fmax(0.0, lo_e[NODE_PITCH] - (pb + p->pitch_min_rad));
            hi_e[NODE_PITCH] = fmax(0.0, hi_e[NODE_PITCH] - (pb - p->pitch_max_rad));
            lo_e[io] = fmax(0.0, lo_e[io] - (p->rotor_speed_min_ratio * om0 - fb));
        }
        for (int c = 0; c < o->nx; c++) {
            if (lo_e[c] <= 0.0 && hi_e[c] <= 0.0) continue;
            relax = true;
            for (int j = 1; j + 1 < o->M; j++) {
                o->yl[var_x(o, j, c)] -= lo_e[c] * w[j] / o->sx[c];
                o->yu[var_x(o, j, c)] += hi_e[c] * w[j] / o->sx[c];
            }
        }
        if (rc.alpha_excess_rad > 0.0 || rc.load_excess > 0.0 || rc.pitch_down_excess_rad > 0.0 ||
            rc.pitch_up_excess_rad > 0.0 || rc.rotor_excess_rad_s > 0.0) {
            relax = true;
            ocp_rows_recover(o, &rc, o->gl, o->gu);
        }
    }
    free(w);
    int rc = 0;
    if (relax || o->relaxed) rc = ocp_make_ipopt(o);
    o->relaxed = relax;
    return rc;
}

/* A warm re-plan's point made to start where the helicopter is: the shifted plan's node 0 is
 * the plan's state and controls at the new start's time, and the pilot has flown otherwise (a
 * dive against the plan's recovery: the lever 3 deg and the stick 3 deg from the plan's, the
 * sink 0.5 m/s), which left IPOPT at its re-plan barrier with a start 0.28 (scaled) infeasible
 * and 60 iterations of short steps. The difference at node 0 is added to the plan and fades
 * linearly, each control's at half its rate limit (so the rate rows still hold where the plan
 * kept them with that margin), each state's over the longest of those (at least 0.2 s). */
#define OCP_BLEND_MIN_S 0.2

static void ocp_blend_start(ocp *o)
{
    const double T = OCP_SCALE_T * o->y[var_t()];
    double fade[NODE_NU], fade_x = OCP_BLEND_MIN_S, du[NODE_NU];
    for (int k = 0; k < NODE_NU; k++) {
        du[k] = 0.0;
        fade[k] = 0.0;
        const double rate = o->def.control_rate_max_rad_s[k];
        if (!(rate > 0.0) || (k == MODEL_COLLECTIVE && o->def.n_prescribed > 0)) continue;
        du[k] = o->u_start[k] - OCP_SCALE_U * o->y[var_u(o, 0, k)];
        fade[k] = fmax(fabs(du[k]) / (0.5 * rate), 1e-9);
        fade_x = fmax(fade_x, fade[k]);
    }
    double dx[NODE_NX_MAX];
    for (int c = 0; c < o->nx; c++)
        dx[c] = (o->x_start[c] - ocp_xoff(o, c)) / o->sx[c] - o->y[var_x(o, 0, c)];
    for (int j = 0; j < o->M; j++) {
        const double t = node_tau(o, j) * T;
        if (t >= fade_x) break;
        for (int c = 0; c < o->nx; c++) {
            const int i = var_x(o, j, c);
            o->y[i] = fmin(fmax(o->y[i] + dx[c] * (1.0 - t / fade_x), o->yl[i]), o->yu[i]);
        }
        for (int k = 0; k < NODE_NU; k++) {
            if (!(t < fade[k])) continue;
            const int i = var_u(o, j, k);
            o->y[i] =
                fmin(fmax(o->y[i] + du[k] / OCP_SCALE_U * (1.0 - t / fade[k]), o->yl[i]), o->yu[i]);
        }
    }
    if (o->v_var) ocp_consistent_inflow(o);
    o->have_vals = o->have_jac = false;
}

/* The acceptable level of every solve without ocp_set_acceptable's stop. */
#define OCP_ACCEPTABLE_TOL 1e-5

ocp_status ocp_solve(ocp *o, ocp_start start, ocp_result *res)
{
    memset(res, 0, sizeof *res);
    if ((o->recovery_s > 0.0 || o->relaxed) && ocp_apply_recovery(o)) {
        res->status = OCP_SOLVER_ERROR;
        snprintf(res->message, sizeof res->message, "IPOPT could not make the problem again");
        return res->status;
    }
    /* The model must be defined at the start, or nothing else is. */
    node_eval ne;
    double x0u[NODE_NU] = {o->y[var_u(o, 0, 0)] * OCP_SCALE_U, o->y[var_u(o, 0, 1)] * OCP_SCALE_U};
    model_guess g0 = {0};
    if (node_evaluate(&o->def.model, o->x_start, x0u, false, &g0, &ne) != MODEL_OK) {
        res->status = OCP_MODEL_ERROR;
        snprintf(res->message, sizeof res->message, "the model cannot be evaluated at the start");
        return res->status;
    }
    if (!o->have_solution) start = OCP_COLD;
    if (start == OCP_REPLAN && o->blend_start) ocp_blend_start(o);
    /* The elastic form starts with each limit's excess what the starting point needs, so that
     * its rows hold there (a cold guess flown from a dive exceeds several; the shifted plan of a
     * warm start, a little where the state has left it). */
    double need[OCP_LIMITS];
    if (o->n_elastic && ocp_rows_excess_needed(o, o->y, need) == 0)
        for (int k = 0; k < o->n_elastic; k++)
            o->y[var_e(o, k)] = fmax(o->y[var_e(o, k)], need[k] / o->tol[k]);
    AddIpoptStrOption(o->prob, "warm_start_init_point", start != OCP_COLD ? "yes" : "no");
    if (start == OCP_REPLAN) {
        /* Measured on the default landing at 100 intervals, re-planned 1 kt or 10 ft at a time:
         * 3 to 6 iterations, where a barrier restarted at 1e-4 took 32 to 80; but from 50 ft
         * away (the active set changes) 50 to 240, where 1e-4 takes about 50. */
        const double mu = 0.1 * o->def.tolerance;
        AddIpoptNumOption(o->prob, "warm_start_bound_push", mu);
        AddIpoptNumOption(o->prob, "warm_start_mult_bound_push", mu);
        AddIpoptNumOption(o->prob, "mu_init", mu);
        o->mu = mu;
    } else if (start == OCP_WARM) {
        /* Measured on the H-V sweep: 1e-4 with a 1e-6 push the quickest (10 s for the
         * diagram; 1e-6: 12 s, 1e-8: 15 s). */
        AddIpoptNumOption(o->prob, "warm_start_bound_push", 1e-6);
        AddIpoptNumOption(o->prob, "warm_start_mult_bound_push", 1e-6);
        AddIpoptNumOption(o->prob, "mu_init", 1e-4);
        o->mu = 1e-4;
    } else {
        AddIpoptNumOption(o->prob, "mu_init", 0.1);
        o->mu = 0.1;
    }
    const bool closing = o->closing_iterations > o->max_iterations;
    AddIpoptIntOption(o->prob, "max_iter", closing ? o->closing_iterations : o->max_iterations);
    o->soft_limit = closing ? o->max_iterations : 0;
    /* IPOPT keeps an option from solve to solve: each solve sets its own. Off: IPOPT's own
     * 15 iterations and 1e-2 violation, at 1e-5. */
    const bool acc = start == OCP_REPLAN && o->acceptable_iterations > 0;
    AddIpoptIntOption(o->prob, "acceptable_iter", acc ? o->acceptable_iterations : 15);
    AddIpoptNumOption(o->prob, "acceptable_tol", acc ? o->acceptable_tol : OCP_ACCEPTABLE_TOL);
    AddIpoptNumOption(o->prob, "acceptable_constr_viol_tol",
                      acc ? o->acceptable_constr_viol_tol : 1e-2);
    o->iterations = 0;
    o->have_vals = o->have_jac = false;
    o->stop_restoration_now = start == OCP_REPLAN && o->stop_at_restoration;
    o->stopped_at_restoration = false;
    o->stopped_below = false;
    o->stopped_soft = o->stopped_above = o->interrupted = false;
    /* The bounds change with the recovery: counted for each solve that may stop above. */
    o->barrier_sides = o->stop_above_e > 0.0 ? ocp_count_barrier_sides(o) : 0;
    const double t0 = clock_monotonic_s();
    o->solve_t0 = t0;
    double obj = 0.0;
    const int st = IpoptSolve(o->prob, o->y, o->g, &obj, o->mult_g, o->mult_l, o->mult_u, o);
    res->solve_time_s = clock_monotonic_s() - t0;
    res->ipopt_status = st;
    res->iterations = o->iterations;
    res->status = o->interrupted              ? OCP_INTERRUPTED
                  : o->stopped_at_restoration ? OCP_RESTORATION_FAILED
                  : o->stopped_soft           ? OCP_MAX_ITERATIONS
                                              : ocp_map_status(st);
    /* E alone, without the smoothing term; the elastic form's E* adds the limits' costs. */
    res->ellipse = ocp_ellipse(o, o->y);
    res->objective = res->ellipse + ocp_limits_cost(o, o->y);
    for (int k = 0; k < o->n_elastic; k++) res->excess[k] = ocp_excess(o, o->y, k);
    (void)obj;
    snprintf(res->message, sizeof res->message, "IPOPT: %s after %d iterations",
             o->stopped_at_restoration ? "stopped at the restoration phase" : ipopt_status_text(st),
             o->iterations);
    if (o->interrupted)
        snprintf(res->message, sizeof res->message, "interrupted by the caller after %d iterations",
                 o->iterations);
    if (o->stopped_soft)
        snprintf(res->message, sizeof res->message,
                 "IPOPT: the iteration limit (%d, not closing in after %d)", o->soft_limit,
                 o->iterations);
    const int jn = o->M - 1;
    res->touchdown_time_s = o->t_start + OCP_SCALE_T * o->y[var_t()];
    res->touchdown_u_mps = o->sx[NODE_U] * o->y[var_x(o, jn, NODE_U)];
    res->touchdown_w_mps = o->sx[NODE_W] * o->y[var_x(o, jn, NODE_W)];
    double viol = 0.0;
    for (int i = 0; i < o->m; i++) {
        if (o->g[i] < o->gl[i]) viol = fmax(viol, o->gl[i] - o->g[i]);
        if (o->g[i] > o->gu[i]) viol = fmax(viol, o->g[i] - o->gu[i]);
    }
    res->max_constraint_violation = viol;
    res->bounded = res->above = false;
    res->gap = 0.0;
    if (o->stopped_above) {
        /* Likewise checked at the point returned: feasible, and above e_min less the gap. */
        const double gap = o->barrier_sides * o->gap_mu;
        res->above = viol <= o->stop_above_viol && res->objective - gap > o->stop_above_e;
        res->gap = res->above ? gap : 0.0;
        res->status = res->above ? OCP_ACCEPTABLE : OCP_MAX_ITERATIONS;
        snprintf(res->message, sizeof res->message,
                 "IPOPT: %s at iteration %d (E %.4f, gap %.3f, violation %.1e)",
                 res->above ? "stopped at a landing above the bound"
                            : "stopped, the point not above the bound",
                 o->iterations, res->objective, gap, viol);
    }
    if (o->stopped_below) {
        /* The point IPOPT returned, checked on its own: feasible and within the bound, a witness;
         * else the stop found none (counted as the iteration limit: the caller's fallbacks). */
        res->bounded = viol <= o->stop_below_viol && res->objective <= o->stop_below_e;
        res->status = res->bounded ? OCP_ACCEPTABLE : OCP_MAX_ITERATIONS;
        snprintf(res->message, sizeof res->message,
                 "IPOPT: %s at iteration %d (E %.4f, violation %.1e)",
                 res->bounded ? "stopped at a landing within the bound"
                              : "stopped, the point not within the bound",
                 o->iterations, res->objective, viol);
    }
    o->have_solution = res->status == OCP_SUCCESS || res->status == OCP_ACCEPTABLE;
    return res->status;
}

int ocp_solution(const ocp *o, trajectory *out)
{
    if (trajectory_alloc(out, o->M)) return -1;
    const model *m = &o->def.model;
    const bool rigid = m->opts.dyn == MODEL_DYN_RIGID;
    out->dyn = m->opts.dyn;
    out->quadratic_controls = o->def.method == OCP_HERMITE_SIMPSON;
    out->quad_start = 0;
    const double T = OCP_SCALE_T * o->y[var_t()];
    for (int j = 0; j < o->M; j++) {
        double x[NODE_NX_MAX], u[NODE_NU];
        ocp_unscale(o, o->y, j, x, u);
        out->t_s[j] = o->t_start + node_tau(o, j) * T;
        double *x6 = out->x + j * TRAJ_NX;
        if (rigid) {
            memcpy(x6, x, TRAJ_NX * sizeof *x6);
        } else {
            x6[TRAJ_Z] = x[0];
            x6[TRAJ_U] = x[1];
            x6[TRAJ_W] = x[2];
            x6[TRAJ_PITCH] = u[MODEL_CYCLIC] + m->p.shaft_tilt_rad;
            x6[TRAJ_Q] = 0.0;
            x6[TRAJ_OMEGA] = x[3];
        }
        out->u[2 * j] = u[0];
        out->u[2 * j + 1] = u[1];
        node_eval ne;
        if (ocp_node((ocp *)o, o->y, j, false, &ne) == MODEL_OK) {
            out->v_mps[j] = ne.e.v * x6[TRAJ_OMEGA] * m->p.rotor_radius_m;
            out->alpha_e_rad[j] = ne.e.alpha_e_rad;
            out->load_factor[j] = 1.0 - ne.e.dw / HELI_G_MPS2;
            out->nu_hat[j] = ne.e.vbar > 0.0 ? ne.e.nu_t / ne.e.vbar : 0.0;
            out->alpha_r_rad[j] = atan2(ne.e.nu_t, ne.e.mu_t);
        }
    }
    return 0;
}
