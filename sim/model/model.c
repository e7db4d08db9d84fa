/* model.c: model construction, option names and the induced-flow functions of docs/model.md 5. */
#include "sim/model/model.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void model_init(model *m, const heli_params *heli, double rho_kg_m3, const model_opts *opts)
{
    memset(m, 0, sizeof *m);
    m->p = *heli;
    if (opts) m->opts = *opts;
    heli_derive(&m->p, rho_kg_m3, &m->d);
    if (m->opts.aero == MODEL_AERO_MODIFIED) {
        m->c1 = 0.5;                             /* Eq. 8 */
        m->c2 = 1.0 / pow(1.0 + sqrt(2.0), 4.0); /* (1 + sqrt 2)^-4 = 0.0294373 */
    } else {
        m->c1 = 1.0;
        m->c2 = 0.0;
    }
    m->hover_eps = m->opts.hover_reg_off ? 0.0 : 0.05;
    m->climb_delta = 0.2;
    m->lambda_ref = 0.0476;
    /* Widths chosen by convergence (docs/model-notes.md): the stall band is born with width
     * proportional to sqrt(Delta), and IPOPT cycles unless that is smoothed over 1e-4. */
    m->smooth_eps_delta = 1e-4;
    m->smooth_eps_x = 1e-2;
    const double omr = heli->rotor_speed_rad_s * heli->rotor_radius_m;
    m->rho_s_r2 = rho_kg_m3 * m->d.disk_area_m2 * omr * omr;
}

/* Indexed by the enums; NULL-terminated for the command line's choices. */
static const char *const aero_names[] = {"modified", "simple", NULL};
static const char *const dyn_names[] = {"rigid", "point-mass", NULL};

static int name_index(const char *const *names, const char *name)
{
    for (int i = 0; names[i]; i++)
        if (!strcmp(name, names[i])) return i;
    return -1;
}

const char *model_aero_name(model_aero a)
{
    return a == MODEL_AERO_SIMPLE ? aero_names[MODEL_AERO_SIMPLE] : aero_names[MODEL_AERO_MODIFIED];
}

int model_aero_from_name(const char *name)
{
    return name_index(aero_names, name);
}

const char *const *model_aero_names(void)
{
    return aero_names;
}

const char *model_dyn_name(model_dyn d)
{
    return d == MODEL_DYN_POINT_MASS ? dyn_names[MODEL_DYN_POINT_MASS] : dyn_names[MODEL_DYN_RIGID];
}

int model_dyn_from_name(const char *name)
{
    return name_index(dyn_names, name);
}

const char *const *model_dyn_names(void)
{
    return dyn_names;
}

const char *model_status_message(model_status s)
{
    switch (s) {
    case MODEL_OK:
        return "ok";
    case MODEL_NO_INFLOW_ROOT:
        return "the induced-flow equation has no root";
    case MODEL_NONFINITE:
        return "non-finite state or controls";
    case MODEL_ROTOR_STOPPED:
        return "the rotor has stopped";
    }
    return "unknown model status";
}

/* Climb blend weight w_c of MODEL 5.4 (C1 smoothstep), as a function of nu_hat. */
static double inflow_blend(const model *m, double nu_hat)
{
    if (m->opts.climb_blend_off) return 1.0;
    const double t = (nu_hat + m->climb_delta) / m->climb_delta;
    if (t <= 0.0) return 0.0;
    if (t >= 1.0) return 1.0;
    return t * t * (3.0 - 2.0 * t);
}

double model_inflow_f(const model *m, double chi, double mu_hat, double nu_hat, double *dfdchi)
{
    const double mu2 = mu_hat * mu_hat, e2 = m->hover_eps * m->hover_eps;
    const double dn = chi - nu_hat;
    double f = chi * chi * (mu2 + dn * dn) - 1.0;
    double df = 2.0 * chi * (mu2 + dn * dn) + 2.0 * chi * chi * dn;
    if (m->opts.aero == MODEL_AERO_MODIFIED) {
        const double s2 = (nu_hat * nu_hat + e2) / (mu2 + nu_hat * nu_hat + e2);
        const double wc = inflow_blend(m, nu_hat), c1 = m->c1, c2 = m->c2;
        const double x = chi > 0.0 ? chi : 0.0;
        const double xc1 = pow(x, c1);
        const double delta = 2.0 * nu_hat * (x * x * x - x * x * xc1) +
                             s2 * (x * x * xc1 * xc1 - (1.0 - c2) * x * x * x * x);
        const double ddelta =
            2.0 * nu_hat * (3.0 * x * x - (2.0 + c1) * x * xc1) +
            s2 * ((2.0 + 2.0 * c1) * x * xc1 * xc1 - 4.0 * (1.0 - c2) * x * x * x);
        f += wc * delta;
        df += wc * ddelta;
    }
    if (dfdchi) *dfdchi = df;
    return f;
}

int model_glauert_roots(double mu_hat, double nu_hat, double roots[4])
{
    /* f(chi) = chi^2 (mu^2 + (chi - nu)^2) - 1 has f' = 2 chi (2 chi^2 - 3 nu chi + nu^2 + mu^2):
     * its critical points split [0, chi_max] into monotone pieces, each holding at most one
     * root, so none is missed (a grid scan misses the double root at nu = 2). */
    const double mu2 = mu_hat * mu_hat;
    const double hi = (nu_hat > 0.0 ? nu_hat : 0.0) + 1.5;
    double cuts[4] = {0.0, 0.0, 0.0, hi};
    int nc = 1;
    const double disc = nu_hat * nu_hat - 8.0 * mu2;
    if (disc >= 0.0) {
        const double sq = sqrt(disc);
        const double c_lo = (3.0 * nu_hat - sq) / 4.0, c_hi = (3.0 * nu_hat + sq) / 4.0;
        if (c_lo > 0.0 && c_lo < hi) cuts[nc++] = c_lo;
        if (c_hi > 0.0 && c_hi < hi && c_hi > c_lo) cuts[nc++] = c_hi;
    }
    cuts[nc++] = hi;
    int n = 0;
    for (int i = 0; i + 1 < nc; i++) {
        double a = cuts[i], b = cuts[i + 1];
        double fa = a * a * (mu2 + (a - nu_hat) * (a - nu_hat)) - 1.0;
        double fb = b * b * (mu2 + (b - nu_hat) * (b - nu_hat)) - 1.0;
        if (fabs(fb) < 1e-14 && i + 2 < nc) { /* a root on a critical point: a double root */
            roots[n++] = b;
            continue;
        }
        if (fa * fb > 0.0) continue;
        for (int it = 0; it < 200 && b - a > 1e-15; it++) {
            const double c = 0.5 * (a + b);
            const double fc = c * c * (mu2 + (c - nu_hat) * (c - nu_hat)) - 1.0;
            if ((fc < 0.0) == (fa < 0.0)) {
                a = c;
                fa = fc;
            } else {
                b = c;
            }
        }
        const double r = 0.5 * (a + b);
        if (n == 0 || fabs(r - roots[n - 1]) > 1e-12) roots[n++] = r;
    }
    return n;
}

double model_inflow_chi(const model *m, double mu_hat, double nu_hat)
{
    if (m->opts.aero == MODEL_AERO_SIMPLE) {
        double r[4];
        const int n = model_glauert_roots(mu_hat, nu_hat, r);
        if (n <= 0) return NAN;
        if (n == 1) return r[0];
        /* [C] MODEL 5.6: the normal-state root below nu_hat = 2, the windmill root above. */
        return nu_hat < 2.0 ? r[n - 1] : r[0];
    }
    /* Safeguarded Newton in the bracket [0, 1 + sqrt 2] that holds every root (MODEL 5.2). */
    double lo = 0.0, hi = 1.0 + sqrt(2.0), x = 1.0;
    for (int it = 0; it < 100; it++) {
        double df;
        const double f = model_inflow_f(m, x, mu_hat, nu_hat, &df);
        if (f < 0.0)
            lo = x;
        else
            hi = x;
        double xn = (df != 0.0) ? x - f / df : 0.5 * (lo + hi);
        if (!(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        if (fabs(xn - x) < 1e-14) return xn;
        x = xn;
    }
    return x;
}
