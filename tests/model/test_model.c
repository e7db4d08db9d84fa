/* test_model.c: the model against docs/model.md Section 16 (an independent implementation of the
 * same page, reproduced by a second one). The tables print 4-5 significant figures; each check
 * allows one unit of the last printed digit (half a unit of rounding in the table and half a
 * unit for the other implementation's rounding). */
#include "testkit.h"

#include "sim/model/model.h"
#include "sim/model/units.h"

#define DEG UNITS_RAD_PER_DEG

static model make(model_aero aero)
{
    heli_params p;
    heli_params_s58(&p);
    model_opts o = {0};
    o.aero = aero;
    model m;
    model_init(&m, &p, 1.225, &o);
    return m;
}

TEST(constants_16_1)
{
    model m = make(MODEL_AERO_MODIFIED);
    const double omr = m.p.rotor_speed_rad_s * m.p.rotor_radius_m;
    const double ct_w = m.d.weight_n / m.rho_s_r2;
    CHECK_NEAR(m.d.solidity, 0.05684, 1e-5);
    CHECK_NEAR(omr, 213.59, 0.01);
    CHECK_NEAR(ct_w, 0.004525, 1e-6);
    CHECK_NEAR(sqrt(ct_w / 2.0), 0.04757, 1e-5);
    CHECK_NEAR(sqrt(m.d.weight_n / (2.0 * 1.225 * m.d.disk_area_m2)), 10.160, 1e-3);
    CHECK_NEAR(m.rho_s_r2, 1.2787e7, 1e3);
    CHECK_NEAR(m.d.lock_number, 9.406, 1e-3);
    CHECK_NEAR(m.d.k_beta_offset, 0.0571, 1e-4); /* k_beta = 0: K_beta is the offset part */
    CHECK_NEAR(m.d.k_gamma, 0.9388, 1e-4);
    CHECK_NEAR(m.d.k1, 0.9899, 1e-4);
    CHECK_NEAR(m.d.k2, 1.3518, 1e-4);
    CHECK_NEAR(m.d.k3, 2.0498, 1e-4);
    CHECK_NEAR(m.d.mass_ratio, 0.1338, 1e-4);
    CHECK_NEAR(m.c2, 0.0294373, 1e-7);
}

TEST(inflow_table_16_2)
{
    model mod = make(MODEL_AERO_MODIFIED), sim = make(MODEL_AERO_SIMPLE);
    heli_params p;
    heli_params_s58(&p);
    model_opts lo = {.hover_reg_off = true, .climb_blend_off = true};
    model lit;
    model_init(&lit, &p, 1.225, &lo);
    /* mu_hat, nu_hat, modified, literal (NAN: undefined), simple */
    static const double rows[][5] = {
        {0, 0, 0.99047, NAN, 1.00000},           {0, -1, 0.61803, 0.56912, 0.61803},
        {0, -0.1, 0.94149, 0.92942, 0.95125},    {0, 0.5, 1.38977, 1.38977, 1.28078},
        {0, 1.0, 1.94088, 1.94088, 1.61803},     {0, 1.55377, 2.41421, 2.41421, 2.04320},
        {0, 1.80310, 1.80310, 1.80310, 2.24795}, {0, 3.0, 0.42578, 0.42578, 0.38197},
        {0.5, 0, 0.93937, 0.93956, 0.93956},     {1.0, 0, 0.78607, 0.78615, 0.78615},
        {2.0, 0, 0.48586, 0.48587, 0.48587},     {1.0, 1.0, 0.99420, 0.99421, 1.00000},
        {0.5, 1.8, 1.07064, 1.07063, 1.93289},   {2.0, 0.5, 0.51218, 0.51219, 0.50000},
        {3.0, -0.5, 0.32150, 0.31750, 0.32150},  {0.3, 2.2, 0.72032, 0.72032, 0.62291},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const double mu = rows[i][0], nu = rows[i][1];
        /* One unit of the fifth decimal, plus the sensitivity to the table's own rounding of
         * nu_hat (5e-6): dchi/dnu_hat is about -9 at the ideal-autorotation point and
         * unbounded at the turning point 1.55377. */
        const double sens =
            fabs(model_inflow_chi(&mod, mu, nu + 5e-6) - model_inflow_chi(&mod, mu, nu - 5e-6)) /
            2.0;
        const double tol = 2e-5 + sens;
        CHECK_NEAR(model_inflow_chi(&mod, mu, nu), rows[i][2], tol);
        if (!isnan(rows[i][3])) CHECK_NEAR(model_inflow_chi(&lit, mu, nu), rows[i][3], tol);
        CHECK_NEAR(model_inflow_chi(&sim, mu, nu), rows[i][4], tol);
    }
    /* The simple model at nu_hat = 2 (a double root at 1) and the windmill branch above it. */
    CHECK_NEAR(model_inflow_chi(&sim, 0.0, 1.999999), 2.41421, 1e-4);
    CHECK_NEAR(model_inflow_chi(&sim, 0.0, 2.0), 1.0, 1e-6);
    double r[4];
    CHECK(model_glauert_roots(0.0, 3.0, r) == 3);
    CHECK_NEAR(r[0], 0.3820, 1e-4);
    CHECK_NEAR(r[1], 2.6180, 1e-4);
    CHECK_NEAR(r[2], 3.3028, 1e-4);
    CHECK(model_glauert_roots(0.3, 2.2, r) == 3);
    CHECK_NEAR(r[0], 0.6229, 1e-4);
    CHECK_NEAR(r[1], 1.6900, 1e-4);
    CHECK_NEAR(r[2], 2.4715, 1e-4);
}

TEST(inflow_identities)
{
    model mod = make(MODEL_AERO_MODIFIED);
    /* Hover: chi^3 + C2 chi^4 = 1. */
    const double xh = model_inflow_chi(&mod, 0, 0);
    CHECK_NEAR(xh * xh * xh + mod.c2 * xh * xh * xh * xh, 1.0, 1e-12);
    /* Ideal vertical autorotation chi = nu_hat at 1.80310 (1.8030961 to 8 figures). */
    CHECK_NEAR(model_inflow_chi(&mod, 0, 1.8030961), 1.8030961, 1e-6);
    /* Fast forward flight: Glauert's 1/mu_hat (agree to 2e-5 at mu_hat = 2, MODEL 16.2). */
    CHECK_NEAR(model_inflow_chi(&mod, 2.0, 0.0), 0.48587, 2e-5);
    /* Windmill: chi -> 1/nu_hat; at nu_hat = 20 the expansion nu = 1/chi + chi^(1/2) holds. */
    const double xw = model_inflow_chi(&mod, 0, 20.0);
    CHECK_NEAR(1.0 / xw + sqrt(xw), 20.0, 2e-3);
    /* C1 = 1, C2 = 0 is exactly Glauert: the residual vanishes at the momentum root. */
    model sim = make(MODEL_AERO_SIMPLE);
    for (double mu = 0.0; mu <= 2.0; mu += 0.25)
        for (double nu = -1.0; nu <= 1.5; nu += 0.25) {
            const double x = model_inflow_chi(&sim, mu, nu);
            CHECK_NEAR(x * x * (mu * mu + (x - nu) * (x - nu)), 1.0, 1e-10);
        }
    /* Every modified root lies in (0, 1 + sqrt 2] and is unique on a grid (MODEL 5.2, 16.10). */
    int multiple = 0;
    for (double mu = 0.0; mu <= 6.0; mu += 0.25)
        for (double nu = -6.0; nu <= 8.0; nu += 0.25) {
            int changes = 0;
            double fprev = model_inflow_f(&mod, 1e-9, mu, nu, NULL);
            for (double x = 0.002; x <= 1.0 + sqrt(2.0) + 1e-9; x += 0.002) {
                const double f = model_inflow_f(&mod, x, mu, nu, NULL);
                if ((f < 0) != (fprev < 0)) changes++;
                fprev = f;
            }
            if (changes != 1) multiple++;
        }
    CHECK_MSG(multiple == 0, "%d grid points without exactly one root", multiple);
}

TEST(flapping_16_3)
{
    model m = make(MODEL_AERO_MODIFIED);
    const double om = m.p.rotor_speed_rad_s;
    /* mu, lambda, theta0, theta_s, qbar, beta_c (deg) */
    static const double rows[][6] = {
        {0, 0.05, 9, 1, 0, -1.0505},
        {0.1, 0.02, 8, 0, 0, -2.0462},
        {0.1, -0.01, 4, 0, 0, -1.2724},
        {0, 0.05, 9, 0, 0.01, 1.2509},
    };
    for (int i = 0; i < 4; i++) {
        const double b = model_flapping(&m, om, rows[i][0], rows[i][1], rows[i][2] * DEG,
                                        rows[i][3] * DEG, rows[i][4]);
        CHECK_NEAR(units_deg(b), rows[i][5], 1e-4);
    }
}

TEST(stall_edges_16_3)
{
    model m = make(MODEL_AERO_MODIFIED);
    double xa, xb;
    static const double rows[][4] = {
        /* lambda_h, theta0 (deg), x_a, x_b */
        {-0.02, 4, 0, 0.2736}, {-0.0158, 3.888, 0, 0.2294}, {-0.05, 2, 0, 0.3985},
        {-0.2, 0, 0, 0.8792},  {0, 8, 0, 0.2500},           {0.01, 14, 0.0776, 0.9224},
        {0.02, 10, 0, 0},      {0.05, 9.4, 0, 0},
    };
    for (int i = 0; i < 8; i++) {
        model_stall_edges(&m, rows[i][0], rows[i][1] * DEG, &xa, &xb);
        CHECK_NEAR(xa, rows[i][2], 1e-4);
        CHECK_NEAR(xb, rows[i][3], 1e-4);
    }
    /* The paper-literal edge (x_a = 0) in the band case. */
    model lit = m;
    lit.opts.stall_literal = true;
    model_stall_edges(&lit, 0.01, 14 * DEG, &xa, &xb);
    CHECK_NEAR(xa, 0.0, 0.0);
    CHECK_NEAR(xb, 0.9224, 1e-4);
}

TEST(coefficients_16_3)
{
    model m = make(MODEL_AERO_MODIFIED), ns = make(MODEL_AERO_SIMPLE);
    double ct, ch, cq;
    model_blade_coeffs(&m, 0.05, -0.03, 3 * DEG, 2 * DEG, -2 * DEG, 0, &ct, &ch, &cq);
    CHECK_NEAR(ct, 0.00485677, 1e-8);
    CHECK_NEAR(ch, 0.00017768, 1e-8);
    CHECK_NEAR(cq, -0.00007045, 1e-8);
    double xa, xb;
    model_stall_edges(&m, -0.03, 3 * DEG, &xa, &xb);
    CHECK_NEAR(xb, 0.3125, 1e-4);
    /* No stall: the simple model's blade element is the same without the stall terms. */
    model_blade_coeffs(&ns, 0.05, -0.03, 3 * DEG, 2 * DEG, -2 * DEG, 0, &ct, &ch, &cq);
    CHECK_NEAR(ct, 0.00502638, 1e-8);
    CHECK_NEAR(ch, 0.00017636, 1e-8);
    CHECK_NEAR(cq, -0.00008174, 1e-8);
    /* The mid-span band. */
    model_blade_coeffs(&m, 0.05, 0.01, 14 * DEG, 0, 0, 0, &ct, &ch, &cq);
    CHECK_NEAR(ct, 0.00648287, 1e-8);
    CHECK_NEAR(ch, 0.00006657, 1e-8);
    CHECK_NEAR(cq, 0.00059869, 1e-8);
    model lit = m;
    lit.opts.stall_literal = true;
    model_blade_coeffs(&lit, 0.05, 0.01, 14 * DEG, 0, 0, 0, &ct, &ch, &cq);
    CHECK_NEAR(ct, 0.00648222, 1e-8);
}

static void rhs_case(model_aero aero, model_eval *e)
{
    model m = make(aero);
    const double x[5] = {20.0, 5.0, 2 * DEG, 3 * DEG, 0.95 * m.p.rotor_speed_rad_s};
    const double c[2] = {6 * DEG, 1 * DEG};
    CHECK(model_eval_full(&m, x, c, 0.0, NULL, e) == MODEL_OK);
}

TEST(end_to_end_16_4_modified)
{
    model_eval e;
    rhs_case(MODEL_AERO_MODIFIED, &e);
    CHECK_NEAR(e.mu_h, 0.098388, 1e-6);
    CHECK_NEAR(e.nu_h, 0.022934, 1e-6);
    CHECK_NEAR(e.mu_t, 0.097330, 1e-6);
    CHECK_NEAR(e.nu_t, 0.027075, 1e-6);
    CHECK_NEAR(e.v, 0.026590, 1e-6);
    CHECK_NEAR(e.lambda_h, 0.003655, 1e-6);
    CHECK_NEAR(e.lambda_t, -0.000486, 1e-6);
    CHECK_NEAR(units_deg(e.beta_c), -2.4241, 1e-4);
    CHECK_NEAR(e.x_b - e.x_a, 0.0, 0.0); /* no stall */
    CHECK_NEAR(e.c_t, 0.0050399, 1e-7);
    CHECK_NEAR(e.c_h, 0.00023067, 1e-8);
    CHECK_NEAR(e.c_q, 0.00007145, 1e-8);
    CHECK_NEAR(e.c_my, 0.00004352, 1e-8);
    CHECK_NEAR(e.thrust_n, 58159, 1);
    CHECK_NEAR(e.hforce_n, 2662, 1);
    CHECK_NEAR(e.torque_n_m, 7036, 1);
    CHECK_NEAR(e.hub_moment_n_m, 4286, 1);
    CHECK_NEAR(e.stab_lift_n, 286.2, 0.1);
    CHECK_NEAR(e.du, -0.43271, 1e-5);
    CHECK_NEAR(e.dw, -0.05719, 1e-5);
    CHECK_NEAR(e.dpitch, 0.05236, 1e-5);
    CHECK_NEAR(e.dq, -0.019806, 1e-6);
    CHECK_NEAR(e.domega, -0.99005, 1e-5);
}

TEST(end_to_end_16_4_simple)
{
    model_eval e;
    rhs_case(MODEL_AERO_SIMPLE, &e);
    CHECK_NEAR(e.mu_t, 0.097327, 1e-6);
    CHECK_NEAR(e.nu_t, 0.027086, 1e-6);
    CHECK_NEAR(e.v, 0.026088, 1e-6);
    CHECK_NEAR(e.lambda_h, 0.003153, 1e-6);
    CHECK_NEAR(e.lambda_t, -0.000998, 1e-6);
    CHECK_NEAR(units_deg(e.beta_c), -2.4303, 1e-4);
    CHECK_NEAR(e.c_t, 0.0050783, 1e-7);
    CHECK_NEAR(e.c_h, 0.00023293, 1e-8);
    CHECK_NEAR(e.c_q, 0.00006879, 1e-8);
    CHECK_NEAR(e.c_my, 0.00004363, 1e-8);
    CHECK_NEAR(e.thrust_n, 58603, 1);
    CHECK_NEAR(e.hforce_n, 2688, 1);
    CHECK_NEAR(e.torque_n_m, 6774, 1);
    CHECK_NEAR(e.hub_moment_n_m, 4297, 1);
    CHECK_NEAR(e.du, -0.43580, 1e-5);
    CHECK_NEAR(e.dw, -0.13245, 1e-5);
    CHECK_NEAR(e.dq, -0.019622, 1e-6);
    CHECK_NEAR(e.domega, -0.95316, 1e-5);
}

int main(void)
{
    RUN(constants_16_1);
    RUN(inflow_table_16_2);
    RUN(inflow_identities);
    RUN(flapping_16_3);
    RUN(stall_edges_16_3);
    RUN(coefficients_16_3);
    RUN(end_to_end_16_4_modified);
    RUN(end_to_end_16_4_simple);
    return TESTKIT_DONE();
}
