/* kernel_real.c: the explicit kernel (kernel.inc) in double precision. */
#include <math.h>

#include "sim/model/model.h"

#define KR           double
#define KEVAL        model_eval
#define KENTRY       model_eval_given_v
#define KSQRT(x)     sqrt(x)
#define KSIN(x)      sin(x)
#define KCOS(x)      cos(x)
#define KPOW(x, p)   pow((x), (p))
#define KATAN2(y, x) atan2((y), (x))
#define KRE(x)       (x)
#define KRESID       k_residual

#include "sim/model/kernel.inc"

/* ---- The induced-velocity solve (MODEL 5.7): the one implicit unknown of the model. ---- */

/* The equation in v whose root is sought: R_v for the modified model (it has one root per
 * (mu_hat, nu_hat), so its roots are those of g(v) = v - vbar chi); for the simple model the
 * root-selected g(v) of MODEL 5.6, mirrored for negative thrust (MODEL 5.5). */
static double solve_fn(const model *m, const k_pre *pre, double v, model_eval *o)
{
    const double r = KRESID(m, pre, v, o);
    if (m->opts.aero == MODEL_AERO_MODIFIED) return r;
    if (!(o->vbar > 0.0)) return v;
    /* g(v) = v - sgn(C_T) vbar chi(mu_hat, sgn nu_hat); o->nu_hat is already mirrored. */
    const double sgn = o->c_t < 0.0 ? -1.0 : 1.0;
    return v - sgn * o->vbar * model_inflow_chi(m, o->mu_hat, o->nu_hat);
}

/* Brent-like bracketed solve (bisection guarded secant) on [a, b] with f(a) < 0 < f(b) or
 * the reverse. Converges to a jump if the function has one instead of a root. */
static double solve_bracketed(const model *m, const k_pre *pre, double a, double fa, double b,
                              double fb, model_eval *o)
{
    for (int it = 0; it < 100; it++) {
        double c = b - fb * (b - a) / (fb - fa); /* secant (regula falsi) */
        const double mid = 0.5 * (a + b);
        if (!(c > fmin(a, b) && c < fmax(a, b)) || it % 4 == 3) c = mid; /* keep shrinking */
        const double fc = solve_fn(m, pre, c, o);
        if (fc == 0.0) return c;
        if ((fc < 0.0) == (fa < 0.0)) {
            a = c;
            fa = fc;
        } else {
            b = c;
            fb = fc;
        }
        if (fabs(b - a) < 1e-13) break;
    }
    return fabs(fa) < fabs(fb) ? a : b;
}

/* Largest root: scan down from an upper bound (MODEL 5.7, 6.5). A non-finite residual (a
 * trial point outside the model's domain) ends the scan at once. */
static int solve_scan(const model *m, const k_pre *pre, double *v_out, model_eval *o)
{
    /* Every root has v <= (1 + sqrt 2) vbar(v); thrust falls with v, so C_T(0) bounds it
     * (with a margin for the stall's small opposite trend). */
    KRESID(m, pre, 0.0, o);
    const double ct0 = fabs(o->c_t);
    if (!isfinite(ct0)) return -1;
    const double lam_h = m->lambda_ref;
    double hi = 1.2 * (1.0 + sqrt(2.0)) * sqrt(0.5 * fmax(ct0, 1e-8)) + 0.5 * lam_h;
    double fhi = solve_fn(m, pre, hi, o);
    for (int k = 0; k < 8 && !(fhi > 0.0); k++) {
        if (!isfinite(fhi)) return -1;
        hi *= 2.0;
        fhi = solve_fn(m, pre, hi, o);
    }
    if (!(fhi > 0.0)) return -1;
    const double step = 0.1 * lam_h * fmax(1.0, sqrt(ct0 / 0.0045));
    const int steps = (int)ceil(hi / step) + 1;
    for (int k = 0; k <= steps; k++) {
        /* R_v(0) = -C_T(0)^2/4 <= 0 (every other term has a factor v): v = 0 always closes the
         * bracket, however narrow the residual's negative well is near zero thrust. */
        const double lo = fmax(hi - step, 0.0);
        const double flo = solve_fn(m, pre, lo, o);
        if (!isfinite(flo)) return -1;
        if (flo <= 0.0) {
            *v_out = flo == 0.0 ? lo : solve_bracketed(m, pre, lo, flo, hi, fhi, o);
            return 0;
        }
        if (lo == 0.0) break; /* the simple model's g(0) > 0: negative thrust, look below */
        hi = lo;
        fhi = flo;
    }
    for (int k = 0; k <= steps; k++) {
        const double lo = hi - step;
        const double flo = solve_fn(m, pre, lo, o);
        if (!isfinite(flo)) return -1;
        if ((flo <= 0.0) != (fhi <= 0.0)) {
            *v_out = solve_bracketed(m, pre, lo, flo, hi, fhi, o);
            return 0;
        }
        hi = lo;
        fhi = flo;
    }
    return -1;
}

/* Continuation from a guess: Newton with the last step's slope, then secant steps. From the
 * previous physics step's root this converges in two or three evaluations; -1 if it does not
 * (then the caller scans). */
static int solve_from_guess(const model *m, const k_pre *pre, model_guess *g, double *v_out,
                            model_eval *o)
{
    const double guess = g->v;
    double v0 = guess, f0 = solve_fn(m, pre, v0, o);
    if (f0 == 0.0) {
        *v_out = v0;
        return 0;
    }
    double v1 = (g->slope > 0.0) ? v0 - f0 / g->slope : guess * (1.0 + 1e-6) + 1e-9;
    if (!(v1 > 0.0) || fabs(v1 - guess) > 0.5 * guess + 0.01) v1 = guess * (1.0 + 1e-6) + 1e-9;
    double f1 = solve_fn(m, pre, v1, o);
    for (int it = 0; it < 12; it++) {
        if (f1 == 0.0) {
            *v_out = v1;
            return 0;
        }
        if (f1 == f0) return -1;
        const double slope = (f1 - f0) / (v1 - v0);
        const double v2 = v1 - f1 / slope;
        if (!(v2 > 0.0) || fabs(v2 - guess) > 0.5 * guess + 0.01) return -1;
        g->slope = slope;
        /* Secant steps converge superlinearly: once a step is below 1e-11 (2e-10 of a hover
         * inflow) the new iterate's own error is orders of magnitude smaller still, far below
         * MODEL 5.6's 1e-12 on chi, so it is accepted without another evaluation. */
        if (fabs(v2 - v1) < 1e-11) {
            *v_out = v2;
            return 0;
        }
        const double f2 = solve_fn(m, pre, v2, o);
        v0 = v1;
        f0 = f1;
        v1 = v2;
        f1 = f2;
    }
    return -1;
}

model_status model_eval_full(const model *m, const double *x, const double *c, double qe,
                             model_guess *guess, model_eval *out)
{
    for (int i = 0; i < MODEL_NX_KERNEL; i++)
        if (!isfinite(x[i])) return MODEL_NONFINITE;
    if (!isfinite(c[0]) || !isfinite(c[1]) || !isfinite(qe)) return MODEL_NONFINITE;
    if (!(x[MODEL_OMEGA] > 1e-3 * m->p.rotor_speed_rad_s)) return MODEL_ROTOR_STOPPED;

    k_pre pre;
    k_prepare(m, x, c, &pre);
    double v = 0.0;
    int rc = -1;
    if (guess && guess->v > 0.0 && isfinite(guess->v))
        rc = solve_from_guess(m, &pre, guess, &v, out);
    if (rc != 0) {
        rc = solve_scan(m, &pre, &v, out);
        if (guess) guess->slope = 0.0;
    }
    if (rc != 0) return MODEL_NO_INFLOW_ROOT;
    if (guess) guess->v = v;

    k_coeffs k;
    double mu_bem, lam_bem;
    k_rotor(m, &pre, v, out, &k, &mu_bem, &lam_bem);
    k_finish(m, x, &pre, qe, out, &k, mu_bem, lam_bem);
    if (!isfinite(out->du) || !isfinite(out->dw) || !isfinite(out->dq) || !isfinite(out->domega))
        return MODEL_NONFINITE;
    return MODEL_OK;
}

/* ---- The pieces, exposed for tests (MODEL 16.3) and the curves command. ---- */

void model_stall_edges(const model *m, double lambda, double theta0, double *x_a, double *x_b)
{
    k_stall_edges(m, lambda, theta0, x_a, x_b);
}

void model_blade_coeffs(const model *m, double mu, double lambda, double theta0, double theta_s,
                        double beta_c, double qbar, double *c_t, double *c_h, double *c_q)
{
    k_coeffs k;
    double xa, xb;
    k_stall_edges(m, lambda, theta0, &xa, &xb);
    k_moments(m, xa, xb, &k);
    *c_t = k_thrust_coeff(m, &k, mu, lambda, theta0, theta_s);
    k_hq_coeffs(m, &k, mu, lambda, theta0, theta_s, beta_c, qbar);
    *c_h = k.c_h;
    *c_q = k.c_q;
}

double model_flapping(const model *m, double omega_rad_s, double mu, double lambda, double theta0,
                      double theta_s, double qbar)
{
    const heli_params *p = &m->p;
    const double kbeta =
        p->flap_spring_n_m_per_rad / (p->flap_inertia_kg_m2 * omega_rad_s * omega_rad_s) +
        m->d.k_beta_offset;
    return k_flapping(m, kbeta, mu, lambda, theta0, theta_s, qbar);
}
