/* plot_demo: writes every figure of figures.h from synthetic but plausible data.
 *
 * Usage: plot_demo DIR [png|svg|both]   (default both; DIR is made if missing)
 *
 * The numbers are made up to look like the paper's S-58 results (docs/model.md 15.7 gives the
 * plausible ranges); they are not solutions of the model. For reviewers to look at the
 * figures, and for the plot tests' manual counterpart.
 */
#define _POSIX_C_SOURCE 200809L

#include "render/plot/figures.h"

#include "sim/model/units.h"

#include <cairo.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define HV_N 41

/* A smooth boundary from the low hover point through the knee to the high hover point. */
static void hv_boundary(double lh, double hh, double uk, double hk, double *u, double *h)
{
    int lower = HV_N / 3;
    for (int i = 0; i <= lower; i++) {
        double s = (double)i / lower;
        h[i] = lh + (hk - lh) * s;
        u[i] = uk * pow(sin(0.5 * UNITS_PI * s), 0.55);
    }
    for (int i = lower + 1; i < HV_N; i++) {
        double s = (double)(i - lower) / (HV_N - 1 - lower);
        h[i] = hk + (hh - hk) * s;
        u[i] = uk * pow(cos(0.5 * UNITS_PI * s), 0.75) * (1.0 - 0.12 * sin(UNITS_PI * s));
    }
}

typedef struct demo {
    const char *dir;
    bool png, svg;
    int failures;
} demo;

static void emit(demo *d, const char *name,
                 plot_status (*write)(const void *, const char *, plot_error *), const void *def)
{
    const char *ext[2] = {".png", ".svg"};
    bool want[2] = {d->png, d->svg};
    for (int k = 0; k < 2; k++) {
        if (!want[k]) continue;
        char path[1024];
        snprintf(path, sizeof path, "%s/%s%s", d->dir, name, ext[k]);
        plot_error err = {0};
        plot_status st = write(def, path, &err);
        if (st != PLOT_OK) {
            fprintf(stderr, "plot_demo: %s: %s: %s\n", path, plot_status_name(st), err.message);
            d->failures++;
        } else {
            printf("%s\n", path);
        }
    }
}

/* Type adapters so that one emit() serves every figure. */
static plot_status write_hv(const void *def, const char *path, plot_error *err)
{
    return figures_hv_write(def, path, err);
}

static void demo_hv(demo *d)
{
    static const struct {
        const char *label;
        double lh, hh, uk, hk;
    } combos[4] = {
        {"RB-MOD (present theory)", 15.0, 470.0, 39.0, 98.0},
        {"RB-SIM", 11.0, 525.0, 43.0, 112.0},
        {"PM-MOD", 21.0, 405.0, 31.0, 88.0},
        {"PM-SIM", 17.0, 440.0, 35.0, 96.0},
    };
    double u[4][HV_N], h[4][HV_N];
    figures_hv_curve curves[4];
    for (int i = 0; i < 4; i++) {
        hv_boundary(combos[i].lh, combos[i].hh, combos[i].uk, combos[i].hk, u[i], h[i]);
        curves[i] = (figures_hv_curve){combos[i].label, u[i],         h[i],         HV_N,
                                       combos[i].lh,    combos[i].hh, combos[i].uk, combos[i].hk};
    }
    static const double test_u[] = {0.0, 0.0, 18.0, 33.0, 40.0, 36.0, 27.0};
    static const double test_h[] = {14.0, 510.0, 40.0, 70.0, 100.0, 170.0, 290.0};
    figures_hv_def hv = figures_hv_def_default();
    hv.page.title = "Effect of dynamic and aerodynamic models on the H-V boundary";
    hv.curves = curves;
    hv.curve_count = 4;
    hv.test_speed_kt = test_u;
    hv.test_height_ft = test_h;
    hv.test_count = sizeof test_u / sizeof test_u[0];
    emit(d, "fig07_hv_models", write_hv, &hv);

    static const struct {
        const char *label;
        double lh, hh, uk, hk;
    } gammas[3] = {
        {"\u03b3 = 0\u00b0 (level)", 15.0, 470.0, 39.0, 98.0},
        {"\u03b3 = \u22125\u00b0 (descent)", 14.0, 500.0, 35.0, 118.0},
        {"\u03b3 = +5\u00b0 (climb)", 16.0, 445.0, 44.0, 80.0},
    };
    for (int i = 0; i < 3; i++) {
        hv_boundary(gammas[i].lh, gammas[i].hh, gammas[i].uk, gammas[i].hk, u[i], h[i]);
        curves[i] = (figures_hv_curve){gammas[i].label, u[i],         h[i],         HV_N,
                                       gammas[i].lh,    gammas[i].hh, gammas[i].uk, gammas[i].hk};
    }
    figures_hv_def g = figures_hv_def_default();
    g.page.title = "Effect of the initial flight-path angle on the unsafe region";
    g.curves = curves;
    g.curve_count = 3;
    emit(d, "fig08_hv_flight_path", write_hv, &g);
}

/* ---- Time histories: a synthetic landing from the high-hover point ------------------------- */

#define TH_N 1401 /* 10 ms samples */

/* 0 before a, 1 after b, smooth in between. */
static double ramp(double t, double a, double b)
{
    if (t <= a) return 0.0;
    if (t >= b) return 1.0;
    double s = (t - a) / (b - a);
    return s * s * (3.0 - 2.0 * s);
}

typedef struct landing {
    size_t n;
    double t[TH_N], h[TH_N], u[TH_N], w[TH_N], pitch[TH_N], omega[TH_N];
    double coll[TH_N], cyc[TH_N], load[TH_N], aoa[TH_N];
    double tf;
} landing;

/* early > 0 makes the flight-test pilot's early, softer collective flare. */
static void make_landing(landing *L, double h0_ft, double tf, double early)
{
    const double omega0 = 239.0 * UNITS_RADPS_PER_RPM, g = 9.80665;
    L->n = TH_N;
    L->tf = tf;
    double dt = tf / (TH_N - 1);
    double wraw[TH_N], integral = 0.0;
    for (size_t i = 0; i < TH_N; i++) {
        double t = i * dt;
        L->t[i] = t;
        double flare = ramp(t, tf - 4.5 - early, tf - 0.3);
        wraw[i] = (0.25 * ramp(t, 0.0, 1.0) + 0.75 * ramp(t, 0.6, 5.0)) * (1.0 - 0.84 * flare);
        if (i > 0) integral += 0.5 * (wraw[i] + wraw[i - 1]) * dt;
    }
    double k = h0_ft * UNITS_M_PER_FT / integral; /* lands at h = 0 at tf */
    double z = 0.0;
    for (size_t i = 0; i < TH_N; i++) {
        double t = L->t[i];
        L->w[i] = k * wraw[i];
        if (i > 0) z += 0.5 * (L->w[i] + L->w[i - 1]) * dt;
        L->h[i] = h0_ft * UNITS_M_PER_FT - z;
        double flare = ramp(t, tf - 4.5 - early, tf - 0.3);
        L->u[i] = 40.0 * UNITS_MPS_PER_KT * ramp(t, 0.8, 7.5) * (1.0 - 0.45 * flare);
        double dive = ramp(t, 0.5, 2.5) * (1.0 - ramp(t, tf - 5.5, tf - 3.5));
        double up = ramp(t, tf - 5.0, tf - 2.5) * (1.0 - ramp(t, tf - 1.6, tf));
        L->pitch[i] = units_rad(1.1 * (1.0 - ramp(t, 0.5, 1.5)) - 17.0 * dive + 16.0 * up);
        double pull = ramp(t, tf - 2.6 - early, tf - 0.2);
        L->coll[i] = units_rad(9.4 - 8.2 * ramp(t, 0.5, 1.6) + (13.5 - 3.5 * (early > 0.0)) * pull);
        L->cyc[i] = units_rad(1.86 - 5.0 * ramp(t, 0.5, 1.8) * (1.0 - ramp(t, tf - 5.5, tf - 4.0)) +
                              5.5 * up);
        double pct = 100.0 - 13.0 * ramp(t, 0.0, 1.6) + 17.0 * ramp(t, 1.6, 6.0) -
                     (22.0 + 6.0 * (early > 0.0)) * pull;
        L->omega[i] = pct / 100.0 * omega0;
        L->aoa[i] = units_rad(9.0 - 5.0 * ramp(t, 0.5, 1.6) + 3.0 * ramp(t, 1.6, 5.0) + 4.0 * pull -
                              2.0 * ramp(t, tf - 0.4, tf));
    }
    for (size_t i = 0; i < TH_N; i++) {
        size_t a = i == 0 ? 0 : i - 1, b = i + 1 < TH_N ? i + 1 : i;
        double dwdt = (L->w[b] - L->w[a]) / ((b - a) * dt);
        L->load[i] = 1.0 - dwdt / g;
    }
    L->load[0] = 1.0;
}

static plot_status write_time(const void *def, const char *path, plot_error *err)
{
    return figures_time_write(def, path, err);
}

static plot_status write_vrs(const void *def, const char *path, plot_error *err)
{
    return figures_vrs_write(def, path, err);
}

static plot_status write_path(const void *def, const char *path, plot_error *err)
{
    return figures_path_write(def, path, err);
}

static plot_status write_flare(const void *def, const char *path, plot_error *err)
{
    return figures_flare_write(def, path, err);
}

/* The debrief's flare figure of a landing: its flare starts where make_landing put them. */
static figures_flare_run flare_run_of(const landing *L, const char *label, double early)
{
    const double dt = L->tf / (TH_N - 1);
    return (figures_flare_run){.label = label,
                               .count = L->n,
                               .height_m = L->h,
                               .collective_rad = L->coll,
                               .pitch_rad = L->pitch,
                               .rotor_speed_rad_s = L->omega,
                               .w_mps = L->w,
                               .collective_start = lround((L->tf - 2.6 - early) / dt),
                               .cyclic_start = lround((L->tf - 5.0) / dt)};
}

static figures_run run_of(const landing *L, const char *label)
{
    return (figures_run){
        .label = label,
        .count = L->n,
        .time_s = L->t,
        .height_m = L->h,
        .u_mps = L->u,
        .w_mps = L->w,
        .pitch_rad = L->pitch,
        .rotor_speed_rad_s = L->omega,
        .collective_rad = L->coll,
        .cyclic_rad = L->cyc,
        .load_factor = L->load,
        .blade_aoa_rad = L->aoa,
        .touchdown_s = L->tf,
    };
}

static void demo_landing(demo *d)
{
    static landing opt, pilot, knee, low;
    make_landing(&opt, 470.0, 14.0, 0.0);
    make_landing(&pilot, 470.0, 13.2, 1.6);
    figures_run runs[2] = {run_of(&opt, "optimal (RB-MOD)"), run_of(&pilot, "flight-test pilot")};

    figures_time_def td = figures_time_def_default();
    td.page.title = "Landing from the high-hover point: pilot against optimal";
    td.runs = runs;
    td.run_count = 2;
    td.nominal_rotor_speed_rad_s = 239.0 * UNITS_RADPS_PER_RPM;
    td.load_factor_max = 1.5;
    td.blade_aoa_max_rad = units_rad(12.0);
    td.collective_min_rad = units_rad(1.0);
    td.collective_max_rad = units_rad(17.0);
    emit(d, "fig10_time_pilot_vs_optimal", write_time, &td);

    figures_time_def t12 = td;
    t12.page.title = "Optimal landing from the high-hover point";
    t12.run_count = 1;
    t12.columns = 1;
    t12.panels = FIGURES_PANEL_HEIGHT | FIGURES_PANEL_W | FIGURES_PANEL_ROTOR |
                 FIGURES_PANEL_COLLECTIVE | FIGURES_PANEL_LOAD | FIGURES_PANEL_AOA;
    emit(d, "fig12_time_optimal", write_time, &t12);

    /* The debrief's flare against height, with its table (made-up figures). */
    figures_flare_run fr[2] = {flare_run_of(&opt, "optimal (RB-MOD)", 0.0),
                               flare_run_of(&pilot, "flight-test pilot", 1.6)};
    static const char *const head[3] = {"", "Collective flare", "Peak"};
    static const char *const cells[6] = {"optimal (RB-MOD)",  "40 ft, 2.6 s", "14.7\u00b0",
                                         "flight-test pilot", "94 ft, 4.2 s", "11.2\u00b0"};
    figures_flare_def fd = figures_flare_def_default();
    fd.page.title = "The flare from the high-hover point: pilot against optimal";
    fd.runs = fr;
    fd.run_count = 2;
    fd.nominal_rotor_speed_rad_s = 239.0 * UNITS_RADPS_PER_RPM;
    fd.collective_min_rad = units_rad(1.0);
    fd.collective_max_rad = units_rad(17.0);
    fd.rotor_min_ratio = 0.7;
    fd.table_cols = 3;
    fd.table_header = head;
    fd.table_cells = cells;
    fd.note = "Synthetic data (plot_demo); autorot debrief draws this figure from flights.";
    emit(d, "debrief_flare", write_flare, &fd);

    /* Fig. 13: the locus of the optimal landing, with alpha_R ~ atan(w/u) and the normal
     * descent rate over v_h = 10.16 m/s (docs/model.md 16.1). */
    static double ratio[TH_N], alpha[TH_N];
    const double v_h = 10.160;
    size_t n = 0;
    for (size_t i = 0; i < opt.n; i += 5) {
        double a = atan2(opt.w[i], opt.u[i]);
        if (opt.u[i] == 0.0 && opt.w[i] == 0.0) a = 0.5 * UNITS_PI; /* hover: vertical */
        ratio[n] = hypot(opt.u[i], opt.w[i]) * sin(a) / v_h;
        alpha[n] = a;
        n++;
    }
    static double tl[TH_N];
    for (size_t i = 0, k = 0; i < opt.n; i += 5) tl[k++] = opt.t[i];
    figures_vrs_locus locus = {"optimal, from high hover", n, tl, ratio, alpha};
    figures_vrs_def vd = figures_vrs_def_default();
    vd.page.title = "Locus of the optimal landing from the high-hover point";
    vd.loci = &locus;
    vd.locus_count = 1;
    emit(d, "fig13_vrs_locus", write_vrs, &vd);

    /* Fig. 9: paths from the three key points. */
    make_landing(&knee, 98.0, 7.0, 0.0);
    make_landing(&low, 15.0, 2.2, 0.0);
    for (size_t i = 0; i < knee.n; i++) /* the knee starts at 39 kt and slows in the flare */
        knee.u[i] = (39.0 - 14.0 * ramp(knee.t[i], 2.0, 7.0)) * UNITS_MPS_PER_KT;
    for (size_t i = 0; i < low.n; i++) low.u[i] = 0.0;
    figures_path paths[3] = {
        {"from high hover (0 kt, 470 ft)", opt.n, opt.h, opt.u, opt.w},
        {"from the knee (39 kt, 98 ft)", knee.n, knee.h, knee.u, knee.w},
        {"from low hover (0 kt, 15 ft)", low.n, low.h, low.u, low.w},
    };
    figures_path_def pd = figures_path_def_default();
    pd.page.title = "Optimal landing paths in (h, u, w)";
    pd.paths = paths;
    pd.path_count = 3;
    emit(d, "fig09_paths", write_path, &pd);
}

/* ---- Model curves: the induced-flow model of docs/model.md 5 ------------------------------- */

#define MC_N 301

/* Residual F(chi) of docs/model.md 5.2 in descent (w_c = 1); simple: C1 = 1, C2 = 0. */
static double inflow_residual(double chi, double mu, double nu, double s2, bool simple)
{
    double c1 = simple ? 1.0 : 0.5, c2 = simple ? 0.0 : pow(1.0 + sqrt(2.0), -4.0);
    double mom = chi * chi * (mu * mu + (chi - nu) * (chi - nu)) - 1.0;
    double delta = 2.0 * nu * (pow(chi, 3.0) - pow(chi, 2.0 + c1)) +
                   s2 * (pow(chi, 2.0 + 2.0 * c1) - (1.0 - c2) * pow(chi, 4.0));
    return mom + delta;
}

/* chi = v / v-bar: the modified model's unique root; for the simple model the normal-state
 * (largest) root below nu = 2 and the windmill (smallest) root from 2 on (docs/model.md 5.6). */
static double inflow_chi(double mu, double nu, bool simple)
{
    double s2 = nu * nu / (mu * mu + nu * nu + 0.0025);
    double hi = simple ? (nu > 0.0 ? nu : 0.0) + 1.5 : 1.0 + sqrt(2.0) + 1e-9;
    double roots[4];
    int nr = 0;
    const int steps = 3000;
    double a = 1e-9, fa = inflow_residual(a, mu, nu, s2, simple);
    for (int i = 1; i <= steps && nr < 4; i++) {
        double b = hi * i / steps, fb = inflow_residual(b, mu, nu, s2, simple);
        if ((fa < 0.0) != (fb < 0.0)) {
            double lo = a, up = b, flo = fa;
            for (int k = 0; k < 60; k++) {
                double m = 0.5 * (lo + up), fm = inflow_residual(m, mu, nu, s2, simple);
                if ((fm < 0.0) == (flo < 0.0)) {
                    lo = m;
                    flo = fm;
                } else {
                    up = m;
                }
            }
            roots[nr++] = 0.5 * (lo + up);
        }
        a = b;
        fa = fb;
    }
    if (nr == 0) return NAN;
    if (!simple) return roots[0];
    return nu < 2.0 ? roots[nr - 1] : roots[0];
}

#define TQ_N 151

/* Monotone piecewise-cubic interpolation (Fritsch & Carlson 1980) through (x[i], y[i]). */
static double pchip(const double *x, const double *y, int n, double xq)
{
    int k = 0;
    while (k < n - 2 && xq > x[k + 1]) k++;
    double d[16];
    for (int i = 0; i < n; i++) {
        if (i == 0 || i == n - 1) {
            int a = i == 0 ? 0 : n - 2;
            d[i] = (y[a + 1] - y[a]) / (x[a + 1] - x[a]);
            continue;
        }
        double s0 = (y[i] - y[i - 1]) / (x[i] - x[i - 1]);
        double s1 = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
        d[i] = s0 * s1 <= 0.0 ? 0.0 : 2.0 / (1.0 / s0 + 1.0 / s1);
    }
    double h = x[k + 1] - x[k], t = (xq - x[k]) / h;
    double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
    double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
    return h00 * y[k] + h10 * h * d[k] + h01 * y[k + 1] + h11 * h * d[k + 1];
}

static plot_status write_inflow(const void *def, const char *path, plot_error *err)
{
    return figures_inflow_write(def, path, err);
}

static plot_status write_torque(const void *def, const char *path, plot_error *err)
{
    return figures_torque_write(def, path, err);
}

static void demo_models(demo *d)
{
    static const double alpha_deg[4] = {90.0, 60.0, 40.0, 20.0};
    static double x[8][MC_N], y[8][MC_N];
    figures_inflow_curve curves[8];
    for (int a = 0; a < 4; a++)
        for (int m = 0; m < 2; m++) {
            int c = 2 * a + m;
            double al = units_rad(alpha_deg[a]);
            double prev = NAN;
            for (int i = 0; i < MC_N; i++) {
                double nu = 3.0 * i / (MC_N - 1);
                double mu = nu / tan(al);
                if (alpha_deg[a] == 90.0) mu = 0.0;
                double chi = inflow_chi(mu, nu, m == 1);
                /* The simple model jumps at nu = 2: leave a gap rather than a vertical line. */
                bool jump = m == 1 && isfinite(prev) && fabs(chi - prev) > 0.3;
                x[c][i] = nu;
                y[c][i] = jump ? NAN : chi;
                prev = chi;
            }
            curves[c] = (figures_inflow_curve){al, m == 1, x[c], y[c], MC_N};
        }
    /* Synthetic "measured" scatter around the modified vertical curve, for the look only. */
    static const double tx[] = {0.2, 0.45, 0.7, 0.95, 1.2, 1.45, 1.7, 1.95, 2.3, 2.7};
    static const double tdev[] = {0.02, -0.05, 0.07, -0.04, 0.06, -0.08, 0.05, -0.06, 0.03, -0.02};
    static double ty[10];
    for (int i = 0; i < 10; i++) ty[i] = inflow_chi(0.0, tx[i], false) + tdev[i];
    figures_inflow_def fd = figures_inflow_def_default();
    fd.page.title = "Induced-flow variation with rate of descent";
    fd.curves = curves;
    fd.curve_count = 8;
    fd.test_descent_ratio = tx;
    fd.test_induced_ratio = ty;
    fd.test_count = 10;
    fd.test_label = "test data (synthetic scatter)";
    emit(d, "fig04_inflow", write_inflow, &fd);

    /* Fig. 6 analogue: docs/model.md 16.9, C_Q / sigma at C_T(W) in vertical descent, through the
     * table's points by monotone cubic interpolation. The simple model jumps at nu = 2. */
    static const double nu[11] = {0.0, 0.5, 1.0, 1.3, 1.6, 1.8, 1.9, 2.0, 2.2, 2.6, 3.0};
    static const double rb_mod[11] = {50.00,  46.19,  48.13,  49.20,  43.01, 13.64,
                                      -12.54, -24.37, -39.41, -60.78, -78.68};
    static const double sim_lo_x[8] = {0.0, 0.5, 1.0, 1.3, 1.6, 1.8, 1.9, 2.0};
    static const double sim_lo[8] = {50.36, 42.06, 35.90, 33.05, 30.70, 29.36, 28.76, 28.18};
    static const double sim_hi_x[3] = {2.0, 2.6, 3.0};
    static const double sim_hi[3] = {-39.0, -68.18, -86.63}; /* 2.0+: extrapolated from 2.2 */
    static double qx[TQ_N], q_mod[TQ_N], sx[TQ_N + 1], q_sim[TQ_N + 1];
    for (int i = 0; i < TQ_N; i++) {
        qx[i] = 3.0 * i / (TQ_N - 1);
        q_mod[i] = pchip(nu, rb_mod, 11, qx[i]) * 1e-4;
    }
    int ns = 0;
    for (int i = 0; i < TQ_N; i++) {
        if (qx[i] <= 2.0) {
            sx[ns] = qx[i];
            q_sim[ns++] = pchip(sim_lo_x, sim_lo, 8, qx[i]) * 1e-4;
        }
    }
    sx[ns] = NAN; /* the jump */
    q_sim[ns++] = NAN;
    for (int i = 0; i < TQ_N; i++) {
        if (qx[i] > 2.0) {
            sx[ns] = qx[i];
            q_sim[ns++] = pchip(sim_hi_x, sim_hi, 3, qx[i]) * 1e-4;
        }
    }
    figures_torque_curve tc[2] = {
        {"present model (modified inflow, root stall)", qx, q_mod, TQ_N},
        {"simple model", sx, q_sim, (size_t)ns},
    };
    static const double ex[] = {0.25, 0.6, 0.9, 1.2, 1.5, 1.75, 2.05, 2.4, 2.8};
    static double ey[9];
    static const double edev[] = {1.5, -2.0, 2.5, -1.0, 3.0, -2.5, 2.0, -1.5, 1.0};
    for (int i = 0; i < 9; i++) {
        /* Around the modified curve, plus a synthetic scatter. */
        ey[i] = (pchip(nu, rb_mod, 11, ex[i]) + edev[i]) * 1e-4;
    }
    figures_torque_def qd = figures_torque_def_default();
    qd.page.title = "Torque required for a constant thrust in vertical descent";
    /* The panel title states the thrust held. */
    qd.curves = tc;
    qd.curve_count = 2;
    qd.test_descent_ratio = ex;
    qd.test_torque_ratio = ey;
    qd.test_count = 9;
    qd.test_label = "test data (synthetic scatter)";
    qd.thrust_ratio = 0.0796;
    emit(d, "fig06_torque", write_torque, &qd);
}

int main(int argc, char **argv)
{
    if (argc < 2 || argc > 3) {
        fprintf(stderr, "usage: plot_demo DIR [png|svg|both]\n");
        return 2;
    }
    demo d = {.dir = argv[1], .png = true, .svg = true};
    if (argc == 3) {
        if (strcmp(argv[2], "png") == 0)
            d.svg = false;
        else if (strcmp(argv[2], "svg") == 0)
            d.png = false;
        else if (strcmp(argv[2], "both") != 0) {
            fprintf(stderr, "plot_demo: format must be png, svg or both\n");
            return 2;
        }
    }
    mkdir(d.dir, 0777); /* an existing DIR is fine; other failures show at the first write */
    demo_hv(&d);
    demo_landing(&d);
    demo_models(&d);
    cairo_debug_reset_static_data(); /* cairo's font caches, freed for leak checkers */
    return d.failures ? 1 : 0;
}
