/* test_trim.c: trim, autorotation, energy balance and the model curves against docs/model.md
 * 16.5-16.9. Tolerances are one unit of the table's last printed digit unless stated. */
#include "testkit.h"

#include "sim/model/curves.h"
#include "sim/model/integrate.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"

#define DEG UNITS_RAD_PER_DEG

static model make(model_aero aero, model_dyn dyn)
{
    heli_params p;
    heli_params_s58(&p);
    model_opts o = {.aero = aero, .dyn = dyn};
    model m;
    model_init(&m, &p, 1.225, &o);
    return m;
}

static trim_status trim_at(const model *m, double kt, int autorot, trim_result *r)
{
    trim_request rq = {.speed_mps = kt * UNITS_MPS_PER_KT, .autorotation = autorot};
    char msg[256];
    const trim_status st = trim_solve(m, &rq, r, msg, sizeof msg);
    if (st != TRIM_OK) fprintf(stderr, "trim at %.0f kt: %s\n", kt, msg);
    return st;
}

TEST(hover_trim_16_5)
{
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    trim_result r;
    CHECK(trim_at(&m, 0, 0, &r) == TRIM_OK);
    CHECK_NEAR(units_deg(r.x[MODEL_PITCH]), 1.09, 0.01);
    CHECK_NEAR(units_deg(r.c[MODEL_COLLECTIVE]), 9.40, 0.01);
    CHECK_NEAR(units_deg(r.c[MODEL_CYCLIC]), 1.86, 0.01);
    CHECK_NEAR(units_deg(r.eval.beta_c), -1.95, 0.01);
    /* TPP level in space, to within the resultant's tilt from the TPP normal that the
     * hub-plane H-force and the c.g. offset leave (about 1e-3 rad here). */
    CHECK_NEAR(units_deg(r.x[MODEL_PITCH] - m.p.shaft_tilt_rad - r.eval.beta_c), 0.0, 0.06);
    CHECK_NEAR(r.eval.v * r.x[MODEL_OMEGA] * m.p.rotor_radius_m, 10.06, 0.01);
    CHECK_NEAR(r.eval.chi, 0.9905, 1e-4);
    CHECK_NEAR(r.eval.x_b - r.eval.x_a, 0.0, 0.0);
    CHECK_NEAR(r.engine_torque_n_m, 30.89e3, 10);
    CHECK_NEAR(r.power_w, 773e3, 1e3);
    model s = make(MODEL_AERO_SIMPLE, MODEL_DYN_RIGID);
    CHECK(trim_at(&s, 0, 0, &r) == TRIM_OK);
    CHECK_NEAR(r.power_w, 779e3, 1e3);
    CHECK_NEAR(r.eval.chi, 1.0, 1e-4);
}

TEST(hover_failure_frozen_controls_16_5)
{
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    trim_result r;
    CHECK(trim_at(&m, 0, 0, &r) == TRIM_OK);
    model_state s = {
        .u_mps = 0, .w_mps = 0, .pitch_rad = r.x[MODEL_PITCH], .omega_rad_s = r.x[MODEL_OMEGA]};
    model_state ds;
    model_eval e;
    model_guess vg = {.v = r.eval.v};
    CHECK(model_deriv(&m, &s, r.c, 0.0, &vg, &ds, &e) == MODEL_OK);
    CHECK_NEAR(ds.omega_rad_s, -4.35, 0.01);
    /* RK4 at 1 ms: its error (~1e-12) is far below the table's digits. */
    const double dt = 1e-3, om0 = m.p.rotor_speed_rad_s;
    static const double rows[][5] = {
        /* t, Omega %, w, n = 1 - dw/g, T/W */
        {0.5, 92.0, 0.38, 0.854, 0.853},
        {1.0, 85.2, 1.37, 0.747, 0.747},
        {2.0, 74.4, 4.66, 0.586, 0.586},
    };
    double t = 0.0;
    for (int i = 0; i < 3; i++) {
        while (t < rows[i][0] - 1e-9) {
            CHECK(model_rk4_step(&m, &s, r.c, 0.0, dt, &vg) == MODEL_OK);
            t += dt;
        }
        CHECK(model_deriv(&m, &s, r.c, 0.0, &vg, &ds, &e) == MODEL_OK);
        CHECK_NEAR(100.0 * s.omega_rad_s / om0, rows[i][1], 0.1);
        CHECK_NEAR(s.w_mps, rows[i][2], 0.01);
        CHECK_NEAR(1.0 - ds.w_mps / HELI_G_MPS2, rows[i][3], 0.001);
        CHECK_NEAR(e.thrust_n / m.d.weight_n, rows[i][4], 0.001);
    }
    CHECK_NEAR(s.z_m, 3.37, 0.01);
    CHECK_NEAR(e.nu_hat, 0.60, 0.01);
}

TEST(vertical_autorotation_16_6)
{
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    trim_result r;
    CHECK(trim_at(&m, 0, 1, &r) == TRIM_OK);
    CHECK_NEAR(r.descent_rate_mps, 18.68, 0.01);
    CHECK_NEAR(units_fpm(r.descent_rate_mps), 3677, 2);
    CHECK_NEAR(r.eval.nu_t / r.eval.vbar, 1.839, 0.001);
    CHECK_NEAR(units_deg(r.c[MODEL_COLLECTIVE]), 3.89, 0.01);
    CHECK_NEAR(r.eval.lambda_t, -0.0158, 1e-4);
    CHECK_NEAR(r.eval.x_b, 0.229, 0.001);
    /* Energy balance: the weight's power W w goes into induced and profile power. Within 1 %
     * (MODEL 16.6): the rest is the stall's extra profile drag and the O(mu^2) terms. */
    const double omr = r.x[MODEL_OMEGA] * m.p.rotor_radius_m;
    const double ww = m.d.weight_n * r.descent_rate_mps;
    const double tv = r.eval.thrust_n * r.eval.v * omr;
    const double p0 =
        1.225 * m.d.disk_area_m2 * omr * omr * omr * m.d.solidity * m.p.profile_drag_coeff / 8.0;
    CHECK_NEAR(ww, 1081e3, 1e3);
    CHECK_NEAR(tv, 884e3, 1e3);
    CHECK_NEAR(p0, 194e3, 1e3);
    CHECK(fabs(ww - (tv + p0)) / ww < 0.01);
    /* Without stall the same point within 0.01 m/s (18.67). */
    model ns = m;
    ns.p.stall_lift_factor = 0.0;
    ns.p.stall_drag_coeff = ns.p.profile_drag_coeff;
    CHECK(trim_at(&ns, 0, 1, &r) == TRIM_OK);
    CHECK_NEAR(r.descent_rate_mps, 18.67, 0.01);
}

TEST(forward_flight_16_7)
{
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    static const double rows[][9] = {
        /* kt, P kW, Theta, theta_0, theta_s, w autorot, theta_0 autorot, x_s */
        {0, 773, 1.09, 9.40, 1.86, 18.68, 3.89, 0.229},
        {20, 656, 0.80, 8.61, 0.91, 12.98, 3.95, 0.212},
        {40, 504, 0.04, 7.67, 0.06, 8.85, 4.10, 0.189},
        {60, 475, -1.09, 7.74, -1.00, 8.02, 4.36, 0.157},
        {80, 544, -2.49, 8.68, -2.60, 8.91, 4.77, 0.127},
        {100, 724, -4.00, 10.59, -5.14, 11.18, 5.46, 0.076},
    };
    double min_w = 1e9, min_kt = -1;
    for (int i = 0; i < 6; i++) {
        trim_result r;
        CHECK(trim_at(&m, rows[i][0], 0, &r) == TRIM_OK);
        CHECK_NEAR(r.power_w / 1e3, rows[i][1], 1.0);
        CHECK_NEAR(units_deg(r.x[MODEL_PITCH]), rows[i][2], 0.01);
        CHECK_NEAR(units_deg(r.c[MODEL_COLLECTIVE]), rows[i][3], 0.01);
        CHECK_NEAR(units_deg(r.c[MODEL_CYCLIC]), rows[i][4], 0.01);
        CHECK(trim_at(&m, rows[i][0], 1, &r) == TRIM_OK);
        CHECK_NEAR(r.descent_rate_mps, rows[i][5], 0.01);
        CHECK_NEAR(units_deg(r.c[MODEL_COLLECTIVE]), rows[i][6], 0.01);
        CHECK_NEAR(r.eval.x_b, rows[i][7], 0.001);
        if (r.descent_rate_mps < min_w) {
            min_w = r.descent_rate_mps;
            min_kt = rows[i][0];
        }
    }
    /* Minimum rate of descent at 60 kt, 8.02 m/s = 1579 ft/min: the S-58's flight manual
     * autorotation figures are of this order (1500-1800 ft/min). */
    CHECK_NEAR(min_kt, 60, 0);
}

TEST(energy_identity_60kt_16_7)
{
    /* Without stall, at the 60 kt autorotation: C_Q = 0 while lambda_H C_T - mu_H C_H +
     * sigma C_d0/8 = -2.8e-6 (the O(mu^2) remainder, 4 % of the profile term). */
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    m.p.stall_lift_factor = 0.0;
    m.p.stall_drag_coeff = m.p.profile_drag_coeff;
    trim_result r;
    CHECK(trim_at(&m, 60, 1, &r) == TRIM_OK);
    const model_eval *e = &r.eval;
    CHECK_NEAR(e->c_q, 0.0, 1e-12);
    const double ident =
        e->lambda_h * e->c_t - e->mu_h * e->c_h + m.d.solidity * m.p.profile_drag_coeff / 8.0;
    CHECK_NEAR(ident, -2.8e-6, 0.1e-6);
}

/* T/W at alpha_e = alpha_max with theta_0 = alpha_max + (4/3)(v - nu_H) (MODEL 16.8): the
 * largest v root of R_v with the collective tied to v. */
static double stall_limited_tw(const model *m, double u, double w, double omega_ratio)
{
    const double x[5] = {u, w, 0.0, 0.0, omega_ratio * m->p.rotor_speed_rad_s};
    model_eval e;
    double c[2] = {0, 0};
    double hi = 0.3, fhi;
    c[0] = m->p.blade_aoa_max_rad;
    model_eval_given_v(m, x, c, 0.0, 0.0, &e);
    const double nu_h = e.nu_h;
    c[0] = m->p.blade_aoa_max_rad + 4.0 / 3.0 * (hi - nu_h);
    model_eval_given_v(m, x, c, hi, 0.0, &e);
    fhi = e.residual;
    double lo = hi;
    for (; lo > 0.0; lo -= 0.001) {
        c[0] = m->p.blade_aoa_max_rad + 4.0 / 3.0 * (lo - nu_h);
        model_eval_given_v(m, x, c, lo, 0.0, &e);
        if ((e.residual < 0) != (fhi < 0)) break;
        hi = lo;
        fhi = e.residual;
    }
    for (int it = 0; it < 100; it++) {
        const double mid = 0.5 * (lo + hi);
        c[0] = m->p.blade_aoa_max_rad + 4.0 / 3.0 * (mid - nu_h);
        model_eval_given_v(m, x, c, mid, 0.0, &e);
        if ((e.residual < 0) == (fhi < 0)) {
            hi = mid;
            fhi = e.residual;
        } else {
            lo = mid;
        }
    }
    CHECK_NEAR(units_deg(e.alpha_e_rad), 12.0, 1e-6);
    return e.thrust_n / m->d.weight_n;
}

TEST(stall_limited_load_factor_16_8)
{
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    const double u30 = 30 * UNITS_MPS_PER_KT;
    CHECK_NEAR(stall_limited_tw(&m, u30, 8.0, 1.0), 1.75, 0.01);
    CHECK_NEAR(stall_limited_tw(&m, u30, 8.0, 0.9), 1.42, 0.01);
    CHECK_NEAR(stall_limited_tw(&m, u30, 8.0, 0.8), 1.13, 0.01);
    CHECK_NEAR(stall_limited_tw(&m, 0.0, 10.0, 1.0), 1.86, 0.01);
    CHECK_NEAR(stall_limited_tw(&m, 0.0, 10.0, 0.9), 1.51, 0.01);
    CHECK_NEAR(stall_limited_tw(&m, 0.0, 10.0, 0.8), 1.20, 0.01);
}

TEST(torque_curve_16_9)
{
    model mod = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    model sim = make(MODEL_AERO_SIMPLE, MODEL_DYN_RIGID);
    model nst = mod;
    nst.p.stall_lift_factor = 0.0;
    nst.p.stall_drag_coeff = nst.p.profile_drag_coeff;
    const double ct = mod.d.weight_n / mod.rho_s_r2;
    static const double rows[][8] = {
        /* nu/vbar, chi, theta_0, CQ/sigma 1e4, x_s, no stall CQ, simple chi, simple CQ */
        {0.0, 0.990, 9.41, 50.00, 0, 50.00, 1.000, 50.36},
        {0.5, 1.390, 8.98, 46.19, 0, 46.19, 1.281, 42.06},
        {1.0, 1.941, 9.20, 48.13, 0, 48.13, 1.618, 35.90},
        {1.3, 2.269, 9.32, 49.20, 0, 49.20, 1.843, 33.05},
        {1.6, 2.406, 8.63, 43.01, 0, 43.01, 2.081, 30.70},
        {1.8, 1.830, 5.36, 13.64, 0, 13.64, 2.245, 29.36},
        {1.9, 1.210, 2.52, -12.54, 0.314, -13.63, 2.329, 28.76},
        {2.2, 0.744, -0.36, -39.41, 0.411, -42.61, 0.642, -46.50},
        {2.6, 0.534, -2.64, -60.78, 0.458, -65.71, 0.469, -68.18},
        {3.0, 0.426, -4.54, -78.68, 0.486, -84.97, 0.382, -86.63},
    };
    const double sig = mod.d.solidity;
    for (int i = 0; i < 10; i++) {
        curves_torque_point pt;
        CHECK(curves_torque(&mod, ct, rows[i][0], &pt) == 0);
        CHECK_NEAR(pt.chi, rows[i][1], 0.001);
        CHECK_NEAR(units_deg(pt.collective_rad), rows[i][2], 0.01);
        CHECK_NEAR(pt.c_q / sig * 1e4, rows[i][3], 0.01);
        CHECK_NEAR(pt.x_s, rows[i][4], 0.001);
        CHECK(curves_torque(&nst, ct, rows[i][0], &pt) == 0);
        CHECK_NEAR(pt.c_q / sig * 1e4, rows[i][5], 0.01);
        CHECK(curves_torque(&sim, ct, rows[i][0], &pt) == 0);
        CHECK_NEAR(pt.chi, rows[i][6], 0.001);
        CHECK_NEAR(pt.c_q / sig * 1e4, rows[i][7], 0.01);
    }
    /* The paper's Fig. 6 trend: the modified torque rises through the vortex ring (1.0 -> 1.3
     * above 0.5), then falls through zero before nu/vbar = 1.9; the simple torque falls
     * monotonically up to nu/vbar = 2. */
    curves_torque_point a, b, c;
    curves_torque(&mod, ct, 0.5, &a);
    curves_torque(&mod, ct, 1.3, &b);
    CHECK(b.c_q > a.c_q);
    curves_torque(&mod, ct, 1.8, &c);
    CHECK(c.c_q > 0);
    curves_torque(&mod, ct, 1.9, &c);
    CHECK(c.c_q < 0);
    double prev = 1e9;
    for (double nu = 0.0; nu < 1.999; nu += 0.05) {
        curves_torque(&sim, ct, nu, &a);
        CHECK(a.c_q < prev);
        prev = a.c_q;
    }
}

TEST(trim_errors)
{
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_RIGID);
    trim_result r;
    char msg[256];
    /* A 20 deg climb at 60 kt needs about W u tan(gamma) = 57.9 kN x 30.9 m/s x 0.36 = 650 kW
     * more than level flight: far beyond the engine. */
    trim_request rq = {.speed_mps = 60 * UNITS_MPS_PER_KT, .flight_path_rad = 20 * DEG};
    CHECK(trim_solve(&m, &rq, &r, msg, sizeof msg) == TRIM_POWER_EXCEEDED);
    CHECK(strstr(msg, "kW") != NULL);
    rq.speed_mps = -1.0;
    CHECK(trim_solve(&m, &rq, &r, msg, sizeof msg) == TRIM_BAD_REQUEST);
    /* Climb power: a 60 kt climb at 5 deg needs level power plus about W w = 157 kW. */
    trim_request climb = {.speed_mps = 60 * UNITS_MPS_PER_KT, .flight_path_rad = 5 * DEG};
    CHECK(trim_solve(&m, &climb, &r, msg, sizeof msg) == TRIM_OK);
    const double ww = m.d.weight_n * 60 * UNITS_MPS_PER_KT * tan(5 * DEG);
    CHECK_REL(r.power_w - 475e3, ww, 0.1);
}

TEST(point_mass_trim)
{
    model m = make(MODEL_AERO_MODIFIED, MODEL_DYN_POINT_MASS);
    trim_result r;
    CHECK(trim_at(&m, 0, 0, &r) == TRIM_OK);
    /* Hover: the thrust carries the weight along the vertical TPP, so phi = 0 and the power
     * is the rigid body's less the TPP tilt's small H-force work (within 1 %). */
    CHECK_NEAR(units_deg(r.c[MODEL_CYCLIC]), 0.0, 0.01);
    CHECK_REL(r.power_w, 773e3, 0.01);
    CHECK(trim_at(&m, 60, 1, &r) == TRIM_OK);
    CHECK_REL(r.descent_rate_mps, 8.02, 0.03);
}

int main(void)
{
    RUN(hover_trim_16_5);
    RUN(hover_failure_frozen_controls_16_5);
    RUN(vertical_autorotation_16_6);
    RUN(forward_flight_16_7);
    RUN(energy_identity_60kt_16_7);
    RUN(stall_limited_load_factor_16_8);
    RUN(torque_curve_16_9);
    RUN(trim_errors);
    RUN(point_mass_trim);
    return TESTKIT_DONE();
}
