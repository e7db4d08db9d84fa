/* trim.c: Newton on the steady-flight residuals (docs/model.md 14). */
#include "sim/model/trim.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "sim/model/units.h"

#define TRIM_N 4 /* unknowns, rigid body (3 for the point mass) */

typedef struct trim_ctx {
    const model *m;
    const trim_request *rq;
    int n;             /* number of unknowns */
    double omega;      /* rotor speed held */
    double w0;         /* powered: the rate of descent set by gamma */
    model_guess guess; /* induced velocity of the last evaluation (continuation) */
} trim_ctx;

/* Maps the unknowns to state, controls and torque. */
static void trim_unpack(const trim_ctx *t, const double *y, double *x, double *c, double *qe)
{
    const int rigid = t->m->opts.dyn == MODEL_DYN_RIGID;
    x[MODEL_U] = t->rq->speed_mps;
    x[MODEL_Q] = 0.0;
    x[MODEL_OMEGA] = t->omega;
    if (rigid) {
        x[MODEL_PITCH] = y[0];
        c[MODEL_COLLECTIVE] = y[1];
        c[MODEL_CYCLIC] = y[2];
    } else {
        c[MODEL_CYCLIC] = y[0]; /* phi */
        x[MODEL_PITCH] = y[0] + t->m->p.shaft_tilt_rad;
        c[MODEL_COLLECTIVE] = y[1];
    }
    const double last = y[t->n - 1];
    if (t->rq->autorotation) {
        *qe = 0.0;
        x[MODEL_W] = last;
    } else {
        *qe = last;
        x[MODEL_W] = t->w0;
    }
}

/* Residuals scaled to comparable size: accelerations over g, the pitch acceleration times
 * a 1 s^2 / 0.01 rad scale, the rotor acceleration over 1 % of Omega_0 per second. */
static int trim_residual(trim_ctx *t, const double *y, double *r, model_eval *e)
{
    double x[MODEL_NX_KERNEL], c[MODEL_NU], qe;
    trim_unpack(t, y, x, c, &qe);
    if (model_eval_full(t->m, x, c, qe, t->guess.v > 0.0 ? &t->guess : NULL, e) != MODEL_OK)
        return -1;
    t->guess.v = e->v;
    const double om0 = t->m->p.rotor_speed_rad_s;
    r[0] = e->du / HELI_G_MPS2;
    r[1] = e->dw / HELI_G_MPS2;
    if (t->n == 4) {
        r[2] = e->dq / 0.01;
        r[3] = e->domega / (0.01 * om0);
    } else {
        r[2] = e->domega / (0.01 * om0);
    }
    return 0;
}

/* Solves a small dense system by Gaussian elimination with partial pivoting. */
static int trim_linsolve(int n, double a[TRIM_N][TRIM_N], double *b)
{
    for (int k = 0; k < n; k++) {
        int piv = k;
        for (int i = k + 1; i < n; i++)
            if (fabs(a[i][k]) > fabs(a[piv][k])) piv = i;
        if (fabs(a[piv][k]) < 1e-300) return -1;
        if (piv != k) {
            for (int j = 0; j < n; j++) {
                const double tmp = a[k][j];
                a[k][j] = a[piv][j];
                a[piv][j] = tmp;
            }
            const double tb = b[k];
            b[k] = b[piv];
            b[piv] = tb;
        }
        for (int i = k + 1; i < n; i++) {
            const double f = a[i][k] / a[k][k];
            for (int j = k; j < n; j++) a[i][j] -= f * a[k][j];
            b[i] -= f * b[k];
        }
    }
    for (int i = n - 1; i >= 0; i--) {
        double s = b[i];
        for (int j = i + 1; j < n; j++) s -= a[i][j] * b[j];
        b[i] = s / a[i][i];
    }
    return 0;
}

static double trim_norm(int n, const double *r)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += r[i] * r[i];
    return sqrt(s);
}

static void trim_msg(char *msg, size_t size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void trim_msg(char *msg, size_t size, const char *fmt, ...)
{
    if (!msg || !size) return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, size, fmt, ap);
    va_end(ap);
}

trim_status trim_solve(const model *m, const trim_request *rq, trim_result *out, char *msg,
                       size_t msg_size)
{
    memset(out, 0, sizeof *out);
    if (msg && msg_size) msg[0] = '\0';
    const heli_params *p = &m->p;
    if (!(isfinite(rq->speed_mps) && rq->speed_mps >= 0.0 && rq->speed_mps < 100.0)) {
        trim_msg(msg, msg_size, "speed %.1f kt is outside 0 to %.0f kt", units_kt(rq->speed_mps),
                 units_kt(100.0));
        return TRIM_BAD_REQUEST;
    }
    if (!(isfinite(rq->flight_path_rad) && fabs(rq->flight_path_rad) <= units_rad(45.0))) {
        trim_msg(msg, msg_size, "flight-path angle %.1f deg is outside -45 to 45 deg",
                 units_deg(rq->flight_path_rad));
        return TRIM_BAD_REQUEST;
    }
    trim_ctx t = {.m = m, .rq = rq};
    t.n = m->opts.dyn == MODEL_DYN_RIGID ? 4 : 3;
    t.omega = rq->omega_rad_s > 0.0 ? rq->omega_rad_s : p->rotor_speed_rad_s;
    t.w0 = -rq->speed_mps * tan(rq->flight_path_rad);

    /* MODEL 14's start: Theta = 0, theta_0 = 8 deg, theta_s = 0, Q_e = 3e4 N m; in
     * autorotation a collective near the autorotative one and a 15 m/s descent. */
    double y[TRIM_N] = {0};
    if (t.n == 4) {
        y[0] = 0.0;
        y[1] = units_rad(rq->autorotation ? 4.0 : 8.0);
        y[2] = 0.0;
        y[3] = rq->autorotation ? 15.0 : 3.0e4;
    } else {
        y[0] = -p->shaft_tilt_rad;
        y[1] = units_rad(rq->autorotation ? 4.0 : 8.0);
        y[2] = rq->autorotation ? 15.0 : 3.0e4;
    }
    const double step[TRIM_N] = {1e-6, 1e-6, 1e-6, 0.0};
    double r[TRIM_N], rn;
    model_eval e;
    if (trim_residual(&t, y, r, &e)) return TRIM_MODEL_ERROR;
    rn = trim_norm(t.n, r);
    int it = 0;
    for (; it < 60 && rn > 1e-11; it++) {
        double jac[TRIM_N][TRIM_N];
        for (int j = 0; j < t.n; j++) {
            double yp[TRIM_N], ym[TRIM_N], rp[TRIM_N], rm[TRIM_N];
            memcpy(yp, y, sizeof yp);
            memcpy(ym, y, sizeof ym);
            const double h = (j == t.n - 1) ? (rq->autorotation ? 1e-5 : 1e-2) : step[j];
            yp[j] += h;
            ym[j] -= h;
            model_eval ej;
            if (trim_residual(&t, yp, rp, &ej) || trim_residual(&t, ym, rm, &ej))
                return TRIM_MODEL_ERROR;
            for (int i = 0; i < t.n; i++) jac[i][j] = (rp[i] - rm[i]) / (2.0 * h);
        }
        double dy[TRIM_N];
        for (int i = 0; i < t.n; i++) dy[i] = -r[i];
        if (trim_linsolve(t.n, jac, dy)) break;
        /* Backtracking on the residual norm keeps Newton inside the model's range. */
        double lam = 1.0;
        int accepted = 0;
        for (int ls = 0; ls < 20; ls++, lam *= 0.5) {
            double yn[TRIM_N], rr[TRIM_N];
            for (int i = 0; i < t.n; i++) yn[i] = y[i] + lam * dy[i];
            model_eval en;
            const model_guess vg = t.guess;
            if (trim_residual(&t, yn, rr, &en) == 0) {
                const double nn = trim_norm(t.n, rr);
                if (nn < rn || nn < 1e-11) {
                    memcpy(y, yn, sizeof y);
                    memcpy(r, rr, sizeof r);
                    rn = nn;
                    e = en;
                    accepted = 1;
                    break;
                }
            }
            t.guess = vg;
        }
        if (!accepted) break;
    }
    double x[MODEL_NX_KERNEL], c[MODEL_NU], qe;
    trim_unpack(&t, y, x, c, &qe);
    /* Re-evaluate on the largest inflow root, the simulation's choice from rest. */
    if (model_eval_full(m, x, c, qe, &t.guess, &e) != MODEL_OK) return TRIM_MODEL_ERROR;
    memcpy(out->x, x, sizeof x);
    memcpy(out->c, c, sizeof c);
    out->engine_torque_n_m = qe;
    out->power_w = qe * t.omega;
    out->power_available_w = p->engine_power_max_w;
    out->descent_rate_mps = x[MODEL_W];
    out->eval = e;
    out->iterations = it;
    if (!(rn <= 1e-9)) {
        trim_msg(msg, msg_size,
                 "trim did not converge at %.1f kt (residual %.2g after %.0f iterations)",
                 units_kt(rq->speed_mps), rn, (double)it);
        return TRIM_NO_CONVERGENCE;
    }
    if (!rq->autorotation && out->power_w > p->engine_power_max_w) {
        trim_msg(msg, msg_size, "needs %.0f kW at the rotor but the engine gives %.0f kW",
                 out->power_w / 1e3, p->engine_power_max_w / 1e3);
        return TRIM_POWER_EXCEEDED;
    }
    if (!rq->autorotation && qe < 0.0) {
        trim_msg(msg, msg_size,
                 "the descent is steeper than autorotation: the rotor would drive the engine "
                 "(%.0f kW)",
                 out->power_w / 1e3);
        return TRIM_CONTROL_LIMIT;
    }
    if (c[MODEL_COLLECTIVE] < p->collective_min_rad - 1e-9 ||
        c[MODEL_COLLECTIVE] > p->collective_max_rad + 1e-9) {
        trim_msg(msg, msg_size, "needs collective %.2f deg, outside the rigging %.1f to %.1f deg",
                 units_deg(c[MODEL_COLLECTIVE]), units_deg(p->collective_min_rad),
                 units_deg(p->collective_max_rad));
        return TRIM_CONTROL_LIMIT;
    }
    if (t.n == 4 && (c[MODEL_CYCLIC] < p->cyclic_min_rad - 1e-9 ||
                     c[MODEL_CYCLIC] > p->cyclic_max_rad + 1e-9)) {
        trim_msg(msg, msg_size, "needs cyclic %.2f deg, outside the rigging %.1f to %.1f deg",
                 units_deg(c[MODEL_CYCLIC]), units_deg(p->cyclic_min_rad),
                 units_deg(p->cyclic_max_rad));
        return TRIM_CONTROL_LIMIT;
    }
    return TRIM_OK;
}
