/* ocp_rows.c: the landing NLP's constraint rows, one block per kind (ocp_internal.h).
 *
 * In row order: the start (the state at the end of the delay), the collocation defects, the
 * path constraints of Eq. 22 (blade angle of attack, load factor), the wheels' clearance [C],
 * the induced-flow residual (modified aerodynamics), the prescribed collective (Fig. 11), the
 * control rates [C], one block per limited control, and in the elastic form [C] the rotor
 * speed's floor, the pitch attitude and the touchdown's pitch (the variables' bounds
 * otherwise), each limit with its excess variable. Each kind is a set of functions and one
 * line of the table below; ocp_rows_build lays the blocks present in a problem out once, and
 * every callback walks them. A new kind of constraint: its functions and a table line here,
 * nothing in ocp.c.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sim/optimal/ocp_internal.h"

/* ---- the start: the state at the end of the delay, z measured from the touchdown ---- */

static int start_count(const ocp *o, int k)
{
    (void)k;
    return o->nx;
}

/* Equality rows (the start, the defects, the residual, the prescribed collective): = 0. */
static void equality_bounds(const ocp *o, const ocp_block *b, double *gl, double *gu)
{
    (void)o;
    for (int r = b->row; r < b->row + b->n; r++) gl[r] = gu[r] = 0.0;
}

static void start_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    for (int c = 0; c < o->nx; c++)
        g[b->row + c] = y[var_x(o, 0, c)] - (o->x_start[c] - ocp_xoff(o, c)) / o->sx[c];
}

/* Emits one Jacobian entry (structure and/or value). */
static void jac_put(ocp_jac *J, int r, int c, double v)
{
    if (J->rows) {
        J->rows[J->e] = r;
        J->cols[J->e] = c;
    }
    if (J->vals) J->vals[J->e] = v;
    J->e++;
}

static void start_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    (void)y;
    for (int c = 0; c < o->nx; c++) jac_put(J, b->row + c, var_x(o, 0, c), 1.0);
}

/* ---- the collocation defects (collocation.h), per interval and state ---- */

static int defect_count(const ocp *o, int k)
{
    (void)k;
    return o->N * colloc_rows(ocp_method_of(o)) * o->nx;
}

static void defect_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    const int nx = o->nx;
    const double T = OCP_SCALE_T * y[var_t()];
    int r = b->row;
    for (int i = 0; i < o->N; i++)
        for (int k = 0; k < colloc_rows(ocp_method_of(o)); k++) {
            const double h = T * interval_frac(o, i);
            colloc_terms t;
            colloc_terms_of(ocp_method_of(o), i, k, &t);
            for (int c = 0; c < nx; c++) {
                double v = 0.0;
                for (int q = 0; q < t.count; q++)
                    v += t.beta[q] * o->sx[c] * y[var_x(o, t.node[q], c)] +
                         t.alpha[q] * h * o->nodes[t.node[q]].out[c];
                g[r++] = v / o->sx[c];
            }
        }
}

static void defect_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    const int nx = o->nx, nb = o->nb;
    const double T = y ? OCP_SCALE_T * y[var_t()] : 0.0;
    int r = b->row;
    for (int i = 0; i < o->N; i++)
        for (int k = 0; k < colloc_rows(ocp_method_of(o)); k++) {
            const double frac = interval_frac(o, i), h = T * frac;
            colloc_terms t;
            colloc_terms_of(ocp_method_of(o), i, k, &t);
            for (int c = 0; c < nx; c++, r++) {
                /* d/dT of sum alpha h f = sum alpha f frac, times the duration's scale. */
                double dT = 0.0;
                if (J->vals)
                    for (int q = 0; q < t.count; q++)
                        dT += t.alpha[q] * o->nodes[t.node[q]].out[c] * frac;
                jac_put(J, r, var_t(), dT * OCP_SCALE_T / o->sx[c]);
                for (int q = 0; q < t.count; q++) {
                    const int j = t.node[q];
                    for (int bb = 0; bb < nb; bb++) {
                        double v = 0.0;
                        if (J->vals) {
                            const node_eval *ne = &o->nodes[j];
                            v = (bb == c ? t.beta[q] * o->sx[c] : 0.0) +
                                t.alpha[q] * h * ne->jac[c][ocp_hcol(o, bb)] * ocp_vscale(o, bb);
                            v /= o->sx[c];
                        }
                        jac_put(J, r, 1 + j * nb + bb, v);
                    }
                }
            }
        }
}

/* The defects are linear in the states and in T h f: their curvature is f's, weighted by the
 * multipliers (w), and f's coupling with T (tw). */
static void defect_weights(const ocp *o, const ocp_block *b, const double *y, const double *lambda,
                           ocp_hess_weights *hw)
{
    const int nx = o->nx;
    const double T = OCP_SCALE_T * y[var_t()];
    int r = b->row;
    for (int i = 0; i < o->N; i++)
        for (int k = 0; k < colloc_rows(ocp_method_of(o)); k++) {
            const double frac = interval_frac(o, i), h = T * frac;
            colloc_terms t;
            colloc_terms_of(ocp_method_of(o), i, k, &t);
            for (int c = 0; c < nx; c++, r++)
                for (int q = 0; q < t.count; q++) {
                    hw->w[t.node[q] * NODE_NOUT + c] += lambda[r] * t.alpha[q] * h / o->sx[c];
                    hw->tw[t.node[q] * NODE_NOUT + c] +=
                        lambda[r] * t.alpha[q] * OCP_SCALE_T * frac / o->sx[c];
                }
        }
}

/* ---- the path constraints of Eq. 22: alpha_e at 0.75R and the load factor, per node ---- */

static int path_count(const ocp *o, int k)
{
    (void)k;
    return 2 * o->M;
}

static void path_bounds(const ocp *o, const ocp_block *b, double *gl, double *gu)
{
    const heli_params *p = &o->def.model.p;
    for (int j = 0; j < o->M; j++) {
        gl[b->row + 2 * j] = -OCP_INF;
        gu[b->row + 2 * j] = p->blade_aoa_max_rad / OCP_SCALE_ALPHA;
        gl[b->row + 2 * j + 1] = 1.0 - p->load_factor_max;
        gu[b->row + 2 * j + 1] = OCP_INF;
    }
}

/* The elastic form: alpha_e - excess <= alpha_max, and n - excess <= n_max, i.e. dw/g + excess
 * >= 1 - n_max (each excess the same at every node: the most the landing exceeds the limit). */
static void path_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    const double ea = ocp_excess(o, y, OCP_LIMIT_BLADE_AOA), en = ocp_excess(o, y, OCP_LIMIT_LOAD);
    for (int j = 0; j < o->M; j++) {
        g[b->row + 2 * j] = (o->nodes[j].out[NODE_OUT_ALPHA_E] - ea) / OCP_SCALE_ALPHA;
        g[b->row + 2 * j + 1] = o->nodes[j].out[NODE_OUT_DW] / HELI_G_MPS2 + en;
    }
}

static void path_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    (void)y;
    for (int j = 0; j < o->M; j++)
        for (int p = 0; p < 2; p++) {
            const int out = p == 0 ? NODE_OUT_ALPHA_E : NODE_OUT_DW;
            const double sc = p == 0 ? OCP_SCALE_ALPHA : HELI_G_MPS2;
            for (int bb = 0; bb < o->nb; bb++) {
                double v = 0.0;
                if (J->vals) v = o->nodes[j].jac[out][ocp_hcol(o, bb)] * ocp_vscale(o, bb) / sc;
                jac_put(J, b->row + 2 * j + p, 1 + j * o->nb + bb, v);
            }
            if (o->n_elastic) {
                const int k = p == 0 ? OCP_LIMIT_BLADE_AOA : OCP_LIMIT_LOAD;
                jac_put(J, b->row + 2 * j + p, var_e(o, k),
                        p == 0 ? -o->tol[k] / OCP_SCALE_ALPHA : o->tol[k]);
            }
        }
}

static void path_weights(const ocp *o, const ocp_block *b, const double *y, const double *lambda,
                         ocp_hess_weights *hw)
{
    (void)y;
    for (int j = 0; j < o->M; j++) {
        hw->w[j * NODE_NOUT + NODE_OUT_ALPHA_E] += lambda[b->row + 2 * j] / OCP_SCALE_ALPHA;
        hw->w[j * NODE_NOUT + NODE_OUT_DW] += lambda[b->row + 2 * j + 1] / HELI_G_MPS2;
    }
}

/* A start beyond the blade angle of attack or the load factor limit: both back over the
 * recovery (ocp_set_recovery). */
static void path_recover(const ocp *o, const ocp_block *b, const ocp_recovery *rc, double *gl,
                         double *gu)
{
    for (int j = 0; j < o->M; j++) {
        gu[b->row + 2 * j] += rc->alpha_excess_rad * rc->weight[j] / OCP_SCALE_ALPHA;
        gl[b->row + 2 * j + 1] -= rc->load_excess * rc->weight[j];
    }
}

/* ---- the wheels' clearance [C]: every contact above the ground before the touchdown (the
 * wheels; for skids the toes, the heels and the tail-rotor guard) ---- */

/* The node's pitch attitude and which variable holds it (state Theta, or phi + i_s). */
static double ocp_pitch(const ocp *o, const double *y, int j, int *var)
{
    if (o->def.model.opts.dyn == MODEL_DYN_RIGID) {
        *var = var_x(o, j, NODE_PITCH);
        return o->sx[NODE_PITCH] * y[*var];
    }
    *var = var_u(o, j, MODEL_CYCLIC);
    return OCP_SCALE_U * y[*var] + o->def.model.p.shaft_tilt_rad;
}

/* Wheel k's depth below the ground-contact level at zero pitch, and its derivatives in Theta
 * (the wheel rows only: the paper's form has none, its ground is the height's bound). */
static double ocp_wheel(const ocp *o, int k, double th, double *d1, double *d2)
{
    const double s = sin(th), c = cos(th);
    if (d1) *d1 = -o->gx[k] * c - o->gz[k] * s;
    if (d2) *d2 = o->gx[k] * s - o->gz[k] * c;
    return -o->gx[k] * s + o->gz[k] * c + o->gr[k] - o->gh;
}

/* ng rows per node before the last (z - h0 is the variable; the touchdown is its bound at the
 * last node, where Theta = 0 puts both wheels on the ground), or none: the paper's form, whose
 * ground is the height variable's bound. */
static int wheel_count(const ocp *o, int k)
{
    (void)k;
    return o->def.wheel_clearance ? o->ng * (o->M - 1) : 0;
}

static void wheel_bounds(const ocp *o, const ocp_block *b, double *gl, double *gu)
{
    (void)o;
    for (int r = b->row; r < b->row + b->n; r++) {
        gl[r] = -OCP_INF;
        gu[r] = 0.0;
    }
}

/* The elastic form: a wheel may be its excess below the ground. */
static void wheel_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    const double ew = ocp_excess(o, y, OCP_LIMIT_WHEEL) / OCP_SCALE_Z;
    for (int j = 0; j < o->M - 1; j++)
        for (int k = 0; k < o->ng; k++) {
            int pv;
            const double th = ocp_pitch(o, y, j, &pv);
            g[b->row + o->ng * j + k] =
                y[var_x(o, j, NODE_Z)] + ocp_wheel(o, k, th, NULL, NULL) / OCP_SCALE_Z - ew;
        }
}

static void wheel_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    for (int j = 0; j < o->M - 1; j++)
        for (int k = 0; k < o->ng; k++) {
            int pv;
            double d1 = 0.0, th = 0.0;
            if (J->vals) {
                th = ocp_pitch(o, y, j, &pv);
                ocp_wheel(o, k, th, &d1, NULL);
            } else {
                ocp_pitch(o, o->y, j, &pv); /* only the variable index is used */
            }
            const double sp =
                o->def.model.opts.dyn == MODEL_DYN_RIGID ? o->sx[NODE_PITCH] : OCP_SCALE_U;
            jac_put(J, b->row + o->ng * j + k, var_x(o, j, NODE_Z), 1.0);
            jac_put(J, b->row + o->ng * j + k, pv, d1 * sp / OCP_SCALE_Z);
            if (o->n_elastic)
                jac_put(J, b->row + o->ng * j + k, var_e(o, OCP_LIMIT_WHEEL),
                        -o->tol[OCP_LIMIT_WHEEL] / OCP_SCALE_Z);
        }
}

/* Curvature in the pitch only (its column of the node's inputs). */
static void wheel_node_curvature(const ocp *o, const ocp_block *b, const double *y,
                                 const double *lambda, int j, double hn[NODE_NIN][NODE_NIN])
{
    if (j >= o->M - 1) return;
    int pv;
    const double th = ocp_pitch(o, y, j, &pv);
    const int pcol =
        o->def.model.opts.dyn == MODEL_DYN_RIGID ? NODE_PITCH : NODE_NX_MAX + MODEL_CYCLIC;
    for (int k = 0; k < o->ng; k++) {
        double d2;
        ocp_wheel(o, k, th, NULL, &d2);
        hn[pcol][pcol] += lambda[b->row + o->ng * j + k] * d2 / OCP_SCALE_Z;
    }
}

/* ---- the induced-flow residual R_v (modified aerodynamics: v is a variable) ---- */

static int resid_count(const ocp *o, int k)
{
    (void)k;
    return o->v_var ? o->M : 0;
}

static void resid_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    (void)y;
    for (int j = 0; j < o->M; j++) g[b->row + j] = o->nodes[j].out[NODE_OUT_RESID];
}

static void resid_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    (void)y;
    for (int j = 0; j < o->M; j++)
        for (int bb = 1; bb < o->nb; bb++) { /* z enters nothing */
            double v = 0.0;
            if (J->vals) v = o->nodes[j].jac[NODE_OUT_RESID][ocp_hcol(o, bb)] * ocp_vscale(o, bb);
            jac_put(J, b->row + j, 1 + j * o->nb + bb, v);
        }
}

static void resid_weights(const ocp *o, const ocp_block *b, const double *y, const double *lambda,
                          ocp_hess_weights *hw)
{
    (void)y;
    for (int j = 0; j < o->M; j++) hw->w[j * NODE_NOUT + NODE_OUT_RESID] += lambda[b->row + j];
}

/* ---- the prescribed collective (Fig. 11): u_0(t_j) on the pilot's history ---- */

void ocp_rows_prescribed_slopes(ocp *o)
{
    /* The prescribed collective between its samples: a monotone cubic Hermite curve (Fritsch
     * and Butland's slopes; level at both ends, and constant outside). The pilot's history is
     * sampled with corners (the lever's stops, the flare's pull), and the NLP evaluates it at
     * t_start + tau_j T with T free: through straight segments its T-derivative jumped at every
     * sample, and IPOPT ran to its iteration limit at 100 intervals on every shipped scenario.
     * The curve keeps the samples, never overshoots them (so never leaves the rigging), and is
     * C1. */
    const int n = o->def.n_prescribed;
    const double *t = o->def.prescribed_t_s, *v = o->def.prescribed_collective_rad;
    double *m = o->presc_slope;
    if (n <= 0) return;
    m[0] = m[n - 1] = 0.0;
    for (int i = 1; i + 1 < n; i++) {
        const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
        const double d0 = (v[i] - v[i - 1]) / h0, d1 = (v[i + 1] - v[i]) / h1;
        m[i] =
            d0 * d1 <= 0.0 ? 0.0 : 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
    }
}

/* The curve at t with its first and second derivatives. */
static double ocp_prescribed(const ocp *o, double t, double *dpdt, double *d2pdt2)
{
    const int n = o->def.n_prescribed;
    const double *ts = o->def.prescribed_t_s, *v = o->def.prescribed_collective_rad;
    const double *m = o->presc_slope;
    *dpdt = *d2pdt2 = 0.0;
    if (n == 1 || t <= ts[0]) return v[0];
    if (t >= ts[n - 1]) return v[n - 1];
    int i = 0;
    while (i + 1 < n - 1 && ts[i + 1] <= t) i++;
    const double h = ts[i + 1] - ts[i], s = (t - ts[i]) / h;
    /* Hermite basis in s on [0, 1] */
    const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
    const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
    const double d00 = 6.0 * s * s - 6.0 * s, d10 = 3.0 * s * s - 4.0 * s + 1.0;
    const double d01 = -d00, d11 = 3.0 * s * s - 2.0 * s;
    const double e00 = 12.0 * s - 6.0, e10 = 6.0 * s - 4.0, e01 = -e00, e11 = 6.0 * s - 2.0;
    const double a = v[i], b = v[i + 1], ma = m[i] * h, mb = m[i + 1] * h;
    *dpdt = (d00 * a + d10 * ma + d01 * b + d11 * mb) / h;
    *d2pdt2 = (e00 * a + e10 * ma + e01 * b + e11 * mb) / (h * h);
    return h00 * a + h10 * ma + h01 * b + h11 * mb;
}

static int presc_count(const ocp *o, int k)
{
    (void)k;
    return o->def.n_prescribed > 0 ? o->M : 0;
}

static void presc_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    const double T = OCP_SCALE_T * y[var_t()];
    for (int j = 0; j < o->M; j++) {
        double d, d2;
        const double t = o->t_start + node_tau(o, j) * T;
        g[b->row + j] =
            y[var_u(o, j, MODEL_COLLECTIVE)] - ocp_prescribed(o, t, &d, &d2) / OCP_SCALE_U;
    }
}

static void presc_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    const double T = y ? OCP_SCALE_T * y[var_t()] : 0.0;
    for (int j = 0; j < o->M; j++) {
        double d = 0.0, d2;
        if (J->vals) ocp_prescribed(o, o->t_start + node_tau(o, j) * T, &d, &d2);
        jac_put(J, b->row + j, var_t(), -d * node_tau(o, j) * OCP_SCALE_T / OCP_SCALE_U);
        jac_put(J, b->row + j, var_u(o, j, MODEL_COLLECTIVE), 1.0);
    }
}

/* The rows' curvature in the duration: -p''(t_j) (tau_j S_T)^2 / S_U. */
static void presc_duration_curvature(const ocp *o, const ocp_block *b, const double *y,
                                     const double *lambda, double *tt)
{
    const double T = OCP_SCALE_T * y[var_t()];
    for (int j = 0; j < o->M; j++) {
        double d, d2;
        const double tau = node_tau(o, j);
        ocp_prescribed(o, o->t_start + tau * T, &d, &d2);
        *tt -= lambda[b->row + j] * d2 * tau * tau * OCP_SCALE_T * OCP_SCALE_T / OCP_SCALE_U;
    }
}

/* ---- the control rates [C], one block per limited control ---- */

/* Rate row pair j (0 to M - 2) of a rate-limited control: coef . u[node] must stay within the
 * rate times dtau T. Trapezoidal: neighbouring nodes' difference over their spacing (the
 * control is linear between them). Hermite-Simpson: the control is the quadratic through the
 * interval's three nodes a, m, b, whose slope is linear in time, so bounding it at the
 * interval's start (j even: -3a + 4m - b) and end (j odd: a - 4m + 3b) over the interval's
 * duration bounds it everywhere; bounding only the node-to-node differences let it reach
 * twice the rate inside. Returns the number of nodes (2 or 3). */
static int ocp_rate_terms(const ocp *o, int j, int node[3], double coef[3], double *dtau)
{
    if (o->def.method != OCP_HERMITE_SIMPSON) {
        node[0] = j;
        node[1] = j + 1;
        coef[0] = -1.0;
        coef[1] = 1.0;
        *dtau = node_dtau(o, j);
        return 2;
    }
    const int i = j / 2;
    node[0] = 2 * i;
    node[1] = 2 * i + 1;
    node[2] = 2 * i + 2;
    const bool start = j % 2 == 0;
    coef[0] = start ? -3.0 : 1.0;
    coef[1] = 4.0 * (start ? 1.0 : -1.0);
    coef[2] = start ? -1.0 : 3.0;
    *dtau = interval_frac(o, i);
    return 3;
}

/* Rate row j of control k: its terms (ocp_rate_terms) and, with y, their sum du, the scaled
 * control's change over the fraction dtau of the duration. Returns the number of terms. */
static int ocp_rate_row(const ocp *o, const double *y, int j, int k, int nd[3], double cf[3],
                        double *dtau, double *du)
{
    const int cnt = ocp_rate_terms(o, j, nd, cf, dtau);
    *du = 0.0;
    if (y)
        for (int p = 0; p < cnt; p++) *du += cf[p] * y[var_u(o, nd[p], k)];
    return cnt;
}

/* The start (the control at the end of the delay), then each slope term over the duration
 * (ocp_rate_terms), within +-rate dtau, in scaled controls and duration. The collective's rate
 * has no rows when the collective is prescribed. */
static int rate_count(const ocp *o, int k)
{
    if (!(o->def.control_rate_max_rad_s[k] > 0.0)) return 0;
    if (k == MODEL_COLLECTIVE && o->def.n_prescribed > 0) return 0;
    return o->M;
}

static void rate_bounds(const ocp *o, const ocp_block *b, double *gl, double *gu)
{
    const double c = o->def.control_rate_max_rad_s[b->k] * OCP_SCALE_T / OCP_SCALE_U;
    int r = b->row;
    gl[r] = gu[r] = 0.0;
    r++;
    for (int j = 0; j + 1 < o->M; j++, r++) {
        int nd[3];
        double cf[3], dtau;
        ocp_rate_terms(o, j, nd, cf, &dtau);
        gl[r] = -c * dtau;
        gu[r] = c * dtau;
    }
}

/* One two-sided row where the linear form, du -+ rate dtau T, needs two one-sided ones: each
 * inequality row brings a slack and a multiplier into IPOPT's KKT system, whose factorisation
 * costs by its rows. */
static void rate_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    const int k = b->k;
    int rr = b->row;
    g[rr++] = y[var_u(o, 0, k)] - o->u_start[k] / OCP_SCALE_U;
    for (int j = 0; j + 1 < o->M; j++) {
        int nd[3];
        double cf[3], dtau, du;
        ocp_rate_row(o, y, j, k, nd, cf, &dtau, &du);
        g[rr++] = du / y[var_t()];
    }
}

static void rate_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    const int k = b->k;
    int rr = b->row;
    jac_put(J, rr, var_u(o, 0, k), 1.0);
    rr++;
    for (int j = 0; j + 1 < o->M; j++, rr++) {
        int nd[3];
        double cf[3], dtau, du;
        const int cnt = ocp_rate_row(o, J->vals ? y : NULL, j, k, nd, cf, &dtau, &du);
        const double yt = J->vals ? y[var_t()] : 1.0;
        for (int p = 0; p < cnt; p++) jac_put(J, rr, var_u(o, nd[p], k), cf[p] / yt);
        jac_put(J, rr, var_t(), -du / (yt * yt));
    }
}

/* lambda du / T: (u, T) and (T, T) terms only, into the node blocks so that the
 * convexification sees them (the (T, T) part with the row's first node). */
static void rate_weights(const ocp *o, const ocp_block *b, const double *y, const double *lambda,
                         ocp_hess_weights *hw)
{
    const int k = b->k;
    const double yt = y[var_t()];
    int rr = b->row + 1;
    for (int j = 0; j + 1 < o->M; j++, rr++) {
        int nd[3];
        double cf[3], dtau, du;
        const int cnt = ocp_rate_row(o, y, j, k, nd, cf, &dtau, &du);
        for (int p = 0; p < cnt; p++)
            hw->rate_t[nd[p] * NODE_NU + k] -= lambda[rr] * cf[p] / (yt * yt);
        hw->rate_t[o->M * NODE_NU + nd[0]] += 2.0 * lambda[rr] * du / (yt * yt * yt);
    }
}

/* ---- the elastic form's state limits: the rotor speed's floor, the pitch attitude, the
 * touchdown's pitch (ocp_def.elastic; otherwise the variables' bounds) ---- */

static int rotor_count(const ocp *o, int k)
{
    (void)k;
    return o->n_elastic ? o->M : 0;
}

static int rotor_var(const ocp *o, int j)
{
    return var_x(o, j, node_index(&o->def.model, NODE_OMEGA));
}

/* Omega_j + excess >= Omega_min at every node (the start's row: what a start below it is given,
 * ocp_set_recovery, keeps it). */
static void rotor_bounds(const ocp *o, const ocp_block *b, double *gl, double *gu)
{
    const heli_params *p = &o->def.model.p;
    const double s = o->sx[node_index(&o->def.model, NODE_OMEGA)];
    for (int j = 0; j < o->M; j++) {
        gl[b->row + j] = p->rotor_speed_min_ratio * p->rotor_speed_rad_s / s;
        gu[b->row + j] = OCP_INF;
    }
}

static void rotor_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    const double s = o->sx[node_index(&o->def.model, NODE_OMEGA)];
    const double e = ocp_excess(o, y, OCP_LIMIT_ROTOR) / s;
    for (int j = 0; j < o->M; j++) g[b->row + j] = y[rotor_var(o, j)] + e;
}

static void rotor_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    (void)y;
    const double s = o->sx[node_index(&o->def.model, NODE_OMEGA)];
    for (int j = 0; j < o->M; j++) {
        jac_put(J, b->row + j, rotor_var(o, j), 1.0);
        jac_put(J, b->row + j, var_e(o, OCP_LIMIT_ROTOR), o->tol[OCP_LIMIT_ROTOR] / s);
    }
}

static void rotor_recover(const ocp *o, const ocp_block *b, const ocp_recovery *rc, double *gl,
                          double *gu)
{
    (void)gu;
    const double s = o->sx[node_index(&o->def.model, NODE_OMEGA)];
    for (int j = 0; j < o->M; j++) gl[b->row + j] -= rc->rotor_excess_rad_s * rc->weight[j] / s;
}

static int pitch_count(const ocp *o, int k)
{
    (void)k;
    return o->n_elastic ? 2 * o->M : 0;
}

/* Theta_j + excess_down >= Theta_min and Theta_j - excess_up <= Theta_max at every node. */
static void pitch_bounds(const ocp *o, const ocp_block *b, double *gl, double *gu)
{
    const heli_params *p = &o->def.model.p;
    const double s = o->sx[NODE_PITCH];
    for (int j = 0; j < o->M; j++) {
        gl[b->row + 2 * j] = p->pitch_min_rad / s;
        gu[b->row + 2 * j] = OCP_INF;
        gl[b->row + 2 * j + 1] = -OCP_INF;
        gu[b->row + 2 * j + 1] = p->pitch_max_rad / s;
    }
}

static void pitch_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    const double s = o->sx[NODE_PITCH];
    const double ed = ocp_excess(o, y, OCP_LIMIT_PITCH_DOWN) / s,
                 eu = ocp_excess(o, y, OCP_LIMIT_PITCH_UP) / s;
    for (int j = 0; j < o->M; j++) {
        const double th = y[var_x(o, j, NODE_PITCH)];
        g[b->row + 2 * j] = th + ed;
        g[b->row + 2 * j + 1] = th - eu;
    }
}

static void pitch_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    (void)y;
    const double s = o->sx[NODE_PITCH];
    for (int j = 0; j < o->M; j++) {
        jac_put(J, b->row + 2 * j, var_x(o, j, NODE_PITCH), 1.0);
        jac_put(J, b->row + 2 * j, var_e(o, OCP_LIMIT_PITCH_DOWN),
                o->tol[OCP_LIMIT_PITCH_DOWN] / s);
        jac_put(J, b->row + 2 * j + 1, var_x(o, j, NODE_PITCH), 1.0);
        jac_put(J, b->row + 2 * j + 1, var_e(o, OCP_LIMIT_PITCH_UP),
                -o->tol[OCP_LIMIT_PITCH_UP] / s);
    }
}

static void pitch_recover(const ocp *o, const ocp_block *b, const ocp_recovery *rc, double *gl,
                          double *gu)
{
    const double s = o->sx[NODE_PITCH];
    for (int j = 0; j < o->M; j++) {
        gl[b->row + 2 * j] -= rc->pitch_down_excess_rad * rc->weight[j] / s;
        gu[b->row + 2 * j + 1] += rc->pitch_up_excess_rad * rc->weight[j] / s;
    }
}

static int touchdown_count(const ocp *o, int k)
{
    (void)k;
    return o->n_elastic ? 1 : 0;
}

/* Theta(t_f) = excess_up - excess_down: the strict form's Theta(t_f) = 0 where it can be. */
static void touchdown_values(const ocp *o, const ocp_block *b, const double *y, double *g)
{
    g[b->row] =
        y[var_x(o, o->M - 1, NODE_PITCH)] + (ocp_excess(o, y, OCP_LIMIT_TOUCHDOWN_NOSE_DOWN) -
                                             ocp_excess(o, y, OCP_LIMIT_TOUCHDOWN_NOSE_UP)) /
                                                o->sx[NODE_PITCH];
}

static void touchdown_jacobian(const ocp *o, const ocp_block *b, const double *y, ocp_jac *J)
{
    (void)y;
    const double s = o->sx[NODE_PITCH];
    jac_put(J, b->row, var_x(o, o->M - 1, NODE_PITCH), 1.0);
    jac_put(J, b->row, var_e(o, OCP_LIMIT_TOUCHDOWN_NOSE_DOWN),
            o->tol[OCP_LIMIT_TOUCHDOWN_NOSE_DOWN] / s);
    jac_put(J, b->row, var_e(o, OCP_LIMIT_TOUCHDOWN_NOSE_UP),
            -o->tol[OCP_LIMIT_TOUCHDOWN_NOSE_UP] / s);
}

/* ---- the elastic form's excesses a point needs (ocp_rows_excess_needed) ---- */

/* The most rows [first, first + count) (every stride-th) exceed their upper (upper true) or
 * lower bound, times scale. */
static double rows_over(const double *g, const double *gl, const double *gu, int first, int count,
                        int stride, bool upper, double scale)
{
    double e = 0.0;
    for (int r = first; r < first + count * stride; r += stride)
        e = fmax(e, (upper ? g[r] - gu[r] : gl[r] - g[r]) * scale);
    return e;
}

static void path_excess(const ocp *o, const ocp_block *b, const double *g, const double *gl,
                        const double *gu, double need[OCP_LIMITS])
{
    need[OCP_LIMIT_BLADE_AOA] = fmax(need[OCP_LIMIT_BLADE_AOA],
                                     rows_over(g, gl, gu, b->row, o->M, 2, true, OCP_SCALE_ALPHA));
    need[OCP_LIMIT_LOAD] =
        fmax(need[OCP_LIMIT_LOAD], rows_over(g, gl, gu, b->row + 1, o->M, 2, false, 1.0));
}

static void wheel_excess(const ocp *o, const ocp_block *b, const double *g, const double *gl,
                         const double *gu, double need[OCP_LIMITS])
{
    need[OCP_LIMIT_WHEEL] =
        fmax(need[OCP_LIMIT_WHEEL], rows_over(g, gl, gu, b->row, b->n, 1, true, OCP_SCALE_Z));
    (void)o;
}

static void rotor_excess(const ocp *o, const ocp_block *b, const double *g, const double *gl,
                         const double *gu, double need[OCP_LIMITS])
{
    const double s = o->sx[node_index(&o->def.model, NODE_OMEGA)];
    need[OCP_LIMIT_ROTOR] =
        fmax(need[OCP_LIMIT_ROTOR], rows_over(g, gl, gu, b->row, o->M, 1, false, s));
}

static void pitch_excess(const ocp *o, const ocp_block *b, const double *g, const double *gl,
                         const double *gu, double need[OCP_LIMITS])
{
    const double s = o->sx[NODE_PITCH];
    need[OCP_LIMIT_PITCH_DOWN] =
        fmax(need[OCP_LIMIT_PITCH_DOWN], rows_over(g, gl, gu, b->row, o->M, 2, false, s));
    need[OCP_LIMIT_PITCH_UP] =
        fmax(need[OCP_LIMIT_PITCH_UP], rows_over(g, gl, gu, b->row + 1, o->M, 2, true, s));
}

static void touchdown_excess(const ocp *o, const ocp_block *b, const double *g, const double *gl,
                             const double *gu, double need[OCP_LIMITS])
{
    (void)gl;
    (void)gu;
    const double th = g[b->row] * o->sx[NODE_PITCH]; /* Theta(t_f) - 0 */
    need[OCP_LIMIT_TOUCHDOWN_NOSE_DOWN] = fmax(need[OCP_LIMIT_TOUCHDOWN_NOSE_DOWN], -th);
    need[OCP_LIMIT_TOUCHDOWN_NOSE_UP] = fmax(need[OCP_LIMIT_TOUCHDOWN_NOSE_UP], th);
}

/* ---- the rows' layouts in time (ocp_shift) ---- */

static void start_layout(const ocp *o, const ocp_block *b, ocp_row_layout *l)
{
    (void)b;
    *l = (ocp_row_layout){.fixed = o->nx};
}
static void defect_layout(const ocp *o, const ocp_block *b, ocp_row_layout *l)
{
    (void)b;
    *l = (ocp_row_layout){.positions = o->N, .lanes = colloc_rows(ocp_method_of(o)) * o->nx};
}
static void path_layout(const ocp *o, const ocp_block *b, ocp_row_layout *l)
{
    (void)b;
    *l = (ocp_row_layout){.positions = o->M, .lanes = 2, .at_nodes = true};
}
static void wheel_layout(const ocp *o, const ocp_block *b, ocp_row_layout *l)
{
    (void)b;
    *l = (ocp_row_layout){.positions = o->M - 1, .lanes = o->ng, .at_nodes = true};
}
static void per_node_layout(const ocp *o, const ocp_block *b, ocp_row_layout *l)
{
    (void)b;
    *l = (ocp_row_layout){.positions = o->M, .lanes = 1, .at_nodes = true};
}
static void touchdown_layout(const ocp *o, const ocp_block *b, ocp_row_layout *l)
{
    (void)o;
    (void)b;
    *l = (ocp_row_layout){.fixed = 1};
}
/* The start, then per interval its slope rows (Hermite-Simpson: the start's and the end's). */
static void rate_layout(const ocp *o, const ocp_block *b, ocp_row_layout *l)
{
    (void)b;
    *l = (ocp_row_layout){
        .fixed = 1, .positions = o->N, .lanes = o->def.method == OCP_HERMITE_SIMPSON ? 2 : 1};
}

/* ---- the table ---- */

static const ocp_block_ops start_ops = {
    .name = "start",
    .count = start_count,
    .bounds = equality_bounds,
    .values = start_values,
    .jacobian = start_jacobian,
    .layout = start_layout,
};
static const ocp_block_ops defect_ops = {
    .name = "defect",
    .count = defect_count,
    .bounds = equality_bounds,
    .values = defect_values,
    .jacobian = defect_jacobian,
    .weights = defect_weights,
    .layout = defect_layout,
};
static const ocp_block_ops path_ops = {
    .name = "path",
    .count = path_count,
    .bounds = path_bounds,
    .values = path_values,
    .jacobian = path_jacobian,
    .weights = path_weights,
    .layout = path_layout,
    .excess = path_excess,
    .recover = path_recover,
};
static const ocp_block_ops wheel_ops = {
    .name = "wheel",
    .count = wheel_count,
    .bounds = wheel_bounds,
    .values = wheel_values,
    .jacobian = wheel_jacobian,
    .node_curvature = wheel_node_curvature,
    .layout = wheel_layout,
    .excess = wheel_excess,
};
static const ocp_block_ops resid_ops = {
    .name = "induced-flow residual",
    .count = resid_count,
    .bounds = equality_bounds,
    .values = resid_values,
    .jacobian = resid_jacobian,
    .weights = resid_weights,
    .layout = per_node_layout,
};
static const ocp_block_ops presc_ops = {
    .name = "prescribed collective",
    .count = presc_count,
    .bounds = equality_bounds,
    .values = presc_values,
    .jacobian = presc_jacobian,
    .duration_curvature = presc_duration_curvature,
    .layout = per_node_layout,
};
static const ocp_block_ops rate_ops = {
    .name = "rate",
    .count = rate_count,
    .bounds = rate_bounds,
    .values = rate_values,
    .jacobian = rate_jacobian,
    .weights = rate_weights,
    .control_duration = true,
    .layout = rate_layout,
};

static const ocp_block_ops rotor_ops = {
    .name = "rotor speed floor",
    .count = rotor_count,
    .bounds = rotor_bounds,
    .values = rotor_values,
    .jacobian = rotor_jacobian,
    .layout = per_node_layout,
    .excess = rotor_excess,
    .recover = rotor_recover,
};
static const ocp_block_ops pitch_ops = {
    .name = "pitch attitude",
    .count = pitch_count,
    .bounds = pitch_bounds,
    .values = pitch_values,
    .jacobian = pitch_jacobian,
    .layout = path_layout,
    .excess = pitch_excess,
    .recover = pitch_recover,
};
static const ocp_block_ops touchdown_ops = {
    .name = "touchdown pitch",
    .count = touchdown_count,
    .bounds = equality_bounds,
    .values = touchdown_values,
    .jacobian = touchdown_jacobian,
    .layout = touchdown_layout,
    .excess = touchdown_excess,
};

/* Every kind, in row order (k: the control of a per-control kind). The elastic form's come
 * last, so that the strict problem's rows are laid out as they always were. */
static const struct {
    const ocp_block_ops *ops;
    int k;
} ocp_row_kinds[] = {
    {&start_ops, 0},
    {&defect_ops, 0},
    {&path_ops, 0},
    {&wheel_ops, 0},
    {&resid_ops, 0},
    {&presc_ops, 0},
    {&rate_ops, MODEL_COLLECTIVE},
    {&rate_ops, MODEL_CYCLIC},
    {&rotor_ops, 0},
    {&pitch_ops, 0},
    {&touchdown_ops, 0},
};
_Static_assert(sizeof ocp_row_kinds / sizeof ocp_row_kinds[0] <= OCP_MAX_BLOCKS,
               "OCP_MAX_BLOCKS holds every kind");

int ocp_rows_build(ocp *o)
{
    int row = 0;
    o->n_blocks = 0;
    for (size_t i = 0; i < sizeof ocp_row_kinds / sizeof ocp_row_kinds[0]; i++) {
        const int n = ocp_row_kinds[i].ops->count(o, ocp_row_kinds[i].k);
        if (n <= 0) continue;
        o->blocks[o->n_blocks++] =
            (ocp_block){.ops = ocp_row_kinds[i].ops, .k = ocp_row_kinds[i].k, .row = row, .n = n};
        row += n;
    }
    return row;
}

void ocp_rows_bounds(ocp *o)
{
    for (int i = 0; i < o->n_blocks; i++) o->blocks[i].ops->bounds(o, &o->blocks[i], o->gl, o->gu);
}

void ocp_rows_values(const ocp *o, const double *y, double *g)
{
    for (int i = 0; i < o->n_blocks; i++) o->blocks[i].ops->values(o, &o->blocks[i], y, g);
}

void ocp_rows_jacobian(const ocp *o, const double *y, ocp_jac *J)
{
    for (int i = 0; i < o->n_blocks; i++) o->blocks[i].ops->jacobian(o, &o->blocks[i], y, J);
}

bool ocp_rows_control_duration(const ocp *o)
{
    for (int i = 0; i < o->n_blocks; i++)
        if (o->blocks[i].ops->control_duration) return true;
    return false;
}

bool ocp_rows_duration_curved(const ocp *o)
{
    for (int i = 0; i < o->n_blocks; i++)
        if (o->blocks[i].ops->duration_curvature || o->blocks[i].ops->control_duration) return true;
    return false;
}

void ocp_rows_weights(const ocp *o, const double *y, const double *lambda, ocp_hess_weights *hw)
{
    for (int i = 0; i < o->n_blocks; i++)
        if (o->blocks[i].ops->weights) o->blocks[i].ops->weights(o, &o->blocks[i], y, lambda, hw);
}

void ocp_rows_node_curvature(const ocp *o, const double *y, const double *lambda, int j,
                             double hn[NODE_NIN][NODE_NIN])
{
    for (int i = 0; i < o->n_blocks; i++)
        if (o->blocks[i].ops->node_curvature)
            o->blocks[i].ops->node_curvature(o, &o->blocks[i], y, lambda, j, hn);
}

void ocp_rows_duration_curvature(const ocp *o, const double *y, const double *lambda, double *tt)
{
    for (int i = 0; i < o->n_blocks; i++)
        if (o->blocks[i].ops->duration_curvature)
            o->blocks[i].ops->duration_curvature(o, &o->blocks[i], y, lambda, tt);
}

double ocp_interval_mid_tau(const ocp *o, int i)
{
    return 0.5 * (colloc_mesh_tau(o->def.mesh_grading, (double)i / o->N) +
                  colloc_mesh_tau(o->def.mesh_grading, (double)(i + 1) / o->N));
}

void ocp_resample(const double *taus, int positions, int lanes, int stride, const double *old,
                  double *out, ocp_tau_map map, void *ctx)
{
    int lo = 0; /* the old position at or below the mapped time (the times only grow) */
    for (int q = 0; q < positions; q++) {
        const double t = map(ctx, taus[q]);
        while (lo + 1 < positions && taus[lo + 1] <= t) lo++;
        const int hi = lo + 1 < positions ? lo + 1 : lo;
        double f = 0.0;
        if (hi > lo && t > taus[lo]) f = fmin((t - taus[lo]) / (taus[hi] - taus[lo]), 1.0);
        for (int l = 0; l < lanes; l++) {
            const double a = old[lo * stride + l], b = old[hi * stride + l];
            out[q * stride + l] = a + f * (b - a);
        }
    }
}

void ocp_rows_resample(const ocp *o, const double *old, double *out, ocp_tau_map map, void *ctx)
{
    double *taus = malloc((size_t)o->M * sizeof *taus);
    for (int i = 0; i < o->n_blocks; i++) {
        const ocp_block *b = &o->blocks[i];
        ocp_row_layout l;
        b->ops->layout(o, b, &l);
        memcpy(out + b->row, old + b->row, (size_t)l.fixed * sizeof *out);
        if (!taus || l.positions <= 0) continue;
        for (int q = 0; q < l.positions; q++)
            taus[q] = l.at_nodes ? node_tau(o, q) : ocp_interval_mid_tau(o, q);
        ocp_resample(taus, l.positions, l.lanes, l.lanes, old + b->row + l.fixed,
                     out + b->row + l.fixed, map, ctx);
    }
    if (!taus) memcpy(out, old, (size_t)o->m * sizeof *out); /* out of memory: unmoved */
    free(taus);
}

void ocp_rows_recover(const ocp *o, const ocp_recovery *rc, double *gl, double *gu)
{
    for (int i = 0; i < o->n_blocks; i++)
        if (o->blocks[i].ops->recover) o->blocks[i].ops->recover(o, &o->blocks[i], rc, gl, gu);
}

int ocp_rows_excess_needed(ocp *o, const double *y, double need[OCP_LIMITS])
{
    for (int k = 0; k < OCP_LIMITS; k++) need[k] = 0.0;
    if (!o->n_elastic) return 0;
    double *yz = malloc((size_t)o->n * sizeof *yz), *g = malloc((size_t)o->m * sizeof *g);
    int rc = -1;
    if (yz && g) {
        memcpy(yz, y, (size_t)o->n * sizeof *yz);
        for (int k = 0; k < o->n_elastic; k++) yz[var_e(o, k)] = 0.0;
        bool ok = true;
        for (int j = 0; j < o->M && ok; j++) {
            double x[NODE_NX_MAX], u[NODE_NU];
            ocp_unscale(o, yz, j, x, u);
            ok = (o->v_var
                      ? node_evaluate_v(&o->def.model, x, u, ocp_v(o, yz, j), false, &o->nodes[j])
                      : node_evaluate(&o->def.model, x, u, false, &o->guess[j], &o->nodes[j])) ==
                 MODEL_OK;
        }
        if (ok) {
            ocp_rows_values(o, yz, g);
            for (int i = 0; i < o->n_blocks; i++)
                if (o->blocks[i].ops->excess)
                    o->blocks[i].ops->excess(o, &o->blocks[i], g, o->gl, o->gu, need);
            rc = 0;
        }
    }
    o->have_vals = o->have_jac = false; /* the caches now hold yz's evaluation */
    free(yz);
    free(g);
    return rc;
}
