/* test_trainer.c: the light trainer's model checks (scenarios/helicopters/r22.json against the
 * figures of the team's helicopter notes, docs/model-notes.md "The light trainer"): its steady
 * autorotation and powered trims, the rotor's decay after a power cut, and its H-V diagram's key
 * points, each asserted at what the model gives today (so that a change is seen) and against
 * the published figure it is checked by, with the difference named.
 *
 *   test_trainer -hv_diagram  the trims, the decay and the key points bracketed by single
 *                             landing solves (seconds; ctest test_trainer)
 *   test_trainer hv_diagram   the whole diagram (autorot hv's sweep, ctest test_trainer_hv,
 *                             label heavy: its code also runs under ASan in test_optimal) */
#include "testkit.h"
#include "trainer_testkit.h"

#include "input/pilots.h"
#include "optimal/optimal_testkit.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"
#include "sim/optimal/hv.h"
#include "sim/world/session.h"

/* Steady autorotation (engine torque 0) at speed_kt and rotor speed ratio r: the rate of
 * descent in ft/min. */
static double glide_fpm(const heli_params *h, double speed_kt, double r)
{
    heli_params p = *h;
    p.rotor_speed_rad_s *= r;
    model m;
    model_init(&m, &p, 1.225, NULL);
    trim_request rq = {.speed_mps = speed_kt * UNITS_MPS_PER_KT, .autorotation = 1};
    trim_result tr;
    char msg[256];
    CHECK_MSG(trim_solve(&m, &rq, &tr, msg, sizeof msg) == TRIM_OK, "%.0f kt: %s", speed_kt, msg);
    return tr.x[MODEL_W] / UNITS_M_PER_FT * 60.0;
}

TEST(steady_autorotation_against_the_flight_manuals)
{
    /* "Approximately 1400 fpm in the glide" at 60-70 KIAS (Nurmi, Rotor & Wing 2005; the
     * glide speed from the POH). The model at 1370 lb and 100 % rotor speed: 1511, 1607 and
     * 1723 ft/min at 60, 65 and 70 kt, 8 to 23 % above it; at 97 % 1435-1634 and at 90 % (the
     * power-off minimum, where pilots glide far) 1274-1448, astride it. Today's values to
     * 2 ft/min (a trim converges to far better); the source's band: the 90-97 % glide at 60 kt
     * within 10 % of 1400. */
    const heli_params h = tk_r22();
    const double kt[3] = {60, 65, 70}, at100[3] = {1511, 1607, 1723};
    for (int i = 0; i < 3; i++) {
        const double g = glide_fpm(&h, kt[i], 1.0);
        printf("  %.0f kt: %.0f ft/min at 100 %%, %.0f at 97 %%, %.0f at 90 %%\n", kt[i], g,
               glide_fpm(&h, kt[i], 0.97), glide_fpm(&h, kt[i], 0.90));
        CHECK_NEAR(g, at100[i], 2.0);
        CHECK(g > 1400.0); /* the difference: the model sinks faster at 100 % */
    }
    CHECK(fabs(glide_fpm(&h, 60, 0.97) / 1400.0 - 1.0) < 0.10);
    CHECK(fabs(glide_fpm(&h, 60, 0.90) / 1400.0 - 1.0) < 0.10);
    /* Best glide "75 KIAS at about 90 % rpm, about 4:1" (POH 3-3 as copied): the model glides
     * 4.9:1 at 90 % and 4.1:1 at 100 %. */
    const double fwd = 75.0 * UNITS_MPS_PER_KT / UNITS_M_PER_FT * 60.0;
    const double ratio90 = fwd / glide_fpm(&h, 75, 0.90), ratio100 = fwd / glide_fpm(&h, 75, 1.0);
    printf("  75 kt: glide ratio %.2f at 90 %%, %.2f at 100 %%\n", ratio90, ratio100);
    CHECK_NEAR(ratio90, 4.87, 0.02);
    CHECK_NEAR(ratio100, 4.08, 0.02);
    /* Vertical: 2668 ft/min, 1.85 times the hover's induced velocity (7.34 m/s), as momentum
     * theory's 1.8-2.0 has it; the magazine's "2000 fpm" (a ratio of 1.39) is no steady
     * vertical descent. */
    const double v0 = glide_fpm(&h, 0, 1.0);
    const double vh = sqrt(h.mass_kg * HELI_G_MPS2 /
                           (2.0 * 1.225 * UNITS_PI * h.rotor_radius_m * h.rotor_radius_m));
    printf("  vertical: %.0f ft/min, %.2f v_h\n", v0, v0 * UNITS_M_PER_FT / 60.0 / vh);
    CHECK_NEAR(v0, 2668, 2.0);
    CHECK(v0 * UNITS_M_PER_FT / 60.0 / vh > 1.8 && v0 * UNITS_M_PER_FT / 60.0 / vh < 2.0);
}

TEST(powered_trim_and_power)
{
    /* Hover at 63 kW of the 81 kW available; 73 kW at the brochure's 96 kt cruise (its "70 %
     * power" would be 60-68 kW: the estimated drag area is a little high); the 102 kt
     * never-exceed speed needs 83 kW, just over the maximum continuous power. Cyclic +6.2 deg
     * in hover to -5.3 deg at 100 kt, inside the +-10 deg rigging. */
    const heli_params h = tk_r22();
    model m;
    model_init(&m, &h, 1.225, NULL);
    const double kt[4] = {0, 96, 100, 102}, kw[4] = {63.3, 73.2, 79.5, 83.0};
    for (int i = 0; i < 4; i++) {
        trim_request rq = {.speed_mps = kt[i] * UNITS_MPS_PER_KT};
        trim_result tr;
        const trim_status st = trim_solve(&m, &rq, &tr, NULL, 0);
        const double p_kw = tr.eval.torque_n_m * tr.x[MODEL_OMEGA] / 1000.0;
        printf("  %.0f kt: %.1f kW, cyclic %.2f deg, pitch %.2f deg\n", kt[i], p_kw,
               units_deg(tr.c[MODEL_CYCLIC]), units_deg(tr.x[MODEL_PITCH]));
        CHECK_NEAR(p_kw, kw[i], 0.5);
        CHECK(i < 3 ? st == TRIM_OK : st != TRIM_OK);
        if (i < 3)
            CHECK(tr.c[MODEL_CYCLIC] > h.cyclic_min_rad && tr.c[MODEL_CYCLIC] < h.cyclic_max_rad);
    }
}

/* The rotor after a power cut at 100 kt with the lever held (the hold pilot), from the
 * telemetry of every step: the ratio at 1.4 s and the times to 90 % and 80 %. */
TEST(rotor_decay_after_the_cut)
{
    /* RHC's test (the company's Q&A, the one measured decay found): at 130 kt with the lever
     * held 1.4 s the R44 decays to 87 % (15 points from 102 %, 10.7 %/s); nothing measured for
     * the R22, whose pilots say it leaves under 2 s to lower the lever against the R44's 4.
     * The model's R22 at 100 kt (79.5 kW, its power near V_NE as the R44's at 130 kt): 83.1 %
     * at 1.4 s, 16.9 points, 17.4 %/s at first = P / (I_R Omega^2): more than the R44 lost, as
     * the anecdote has it, but 1.13 times its points where "half the time" would be about
     * twice (if that is right, I_R is nearer 130 than 160 kg m^2: docs/model-notes.md). 90 %,
     * the power-off minimum, after 0.665 s; 80 %, the stall rule, after 1.921 s. */
    scenario *sc = tk_scenario("scenarios/r22/level-60kt-500ft.json");
    if (!sc) return;
    sc->initial_speed_mps = 100.0 * UNITS_MPS_PER_KT;
    sc->initial_height_m = 3000.0 * UNITS_M_PER_FT;
    sc->failure_time_s = 1.0;
    sc->time_limit_s = 4.0;
    pilot pl;
    char msg[256];
    CHECK(pilot_hold_create(&pl, msg, sizeof msg) == 0);
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.pilot = &pl;
    d.telemetry_every = 0;
    session *s = session_create(&d, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    double at_1_4 = 0.0, t90 = -1.0, t80 = -1.0, rate0 = 0.0;
    while (s && session_step(s) == SESSION_RUNNING) {
        const telemetry_row *r = session_last_row(s);
        const double ratio = r->rotor_rad_s / sc->heli.rotor_speed_rad_s;
        const double t = r->time_since_failure_s;
        if (t > 0.0 && t <= 0.0105) rate0 = (1.0 - ratio) / t;
        if (t90 < 0.0 && ratio < 0.90) t90 = t;
        if (t80 < 0.0 && ratio < 0.80) t80 = t;
        if (fabs(t - 1.4) < 0.0005) at_1_4 = ratio;
    }
    printf("  1.4 s after the cut: %.2f %%; first %.1f %%/s; 90 %% at %.3f s, 80 %% at %.3f s\n",
           100 * at_1_4, 100 * rate0, t90, t80);
    CHECK_NEAR(100 * at_1_4, 83.07, 0.1);
    CHECK_NEAR(100 * rate0, 17.4, 0.2);
    CHECK_NEAR(t90, 0.665, 0.003);
    CHECK_NEAR(t80, 1.921, 0.003);
    CHECK(100 * (1.0 - at_1_4) > 15.0); /* more points than the R44's measured 15 */
    session_destroy(s);
    pilot_destroy(&pl);
    free(sc);
}

/* The H-V definition autorot hv uses for a helicopter at its file's weight at sea level. */
static void r22_hv_def(hv_def *d, const heli_params *h)
{
    hv_def_default(d);
    model_init(&d->landing.ocp.model, h, 1.225, NULL);
    d->landing.ocp.u_limit_mps = h->touchdown_u_max_mps;
    d->landing.ocp.w_limit_mps = h->touchdown_w_max_mps;
}

TEST(hv_key_points_bracketed)
{
    /* The diagram's key points as autorot hv gives them today (hv_diagram below): low hover
     * 10.9 ft, high hover 208.8 ft, knee 23.8 kt at 50 ft; each bracketed by two landings of
     * the same problem, safe on one side and not on the other (E* against 1): a foot either
     * side of the low hover, 5 ft of the high one, a knot of the knee, beyond the sweep's own
     * resolution (0.01 on E*: tenths of a foot and of a knot). */
    const heli_params h = tk_r22();
    hv_def d;
    r22_hv_def(&d, &h);
    char err[256];
    landing *l = landing_create(&d.landing, err, sizeof err);
    CHECK_MSG(l != NULL, "%s", err);
    if (!l) return;
    static const struct {
        double ft, kt;
        bool safe;
    } pts[] = {
        {10, 0, true},     {12, 0, false},   /* low hover 10.9 ft */
        {204, 0, false},   {214, 0, true},   /* high hover 208.8 ft */
        {50, 22.8, false}, {50, 24.8, true}, /* the knee, 23.8 kt at 50 ft */
    };
    for (size_t i = 0; i < sizeof pts / sizeof pts[0]; i++) {
        landing_result res;
        const ocp_status st = landing_solve(l, pts[i].ft * UNITS_M_PER_FT,
                                            pts[i].kt * UNITS_MPS_PER_KT, OCP_COLD, &res);
        const double e = res.ocp.objective;
        printf("  %4.0f ft %4.1f kt: E* %.3f (%s)\n", pts[i].ft, pts[i].kt, e, ocp_status_name(st));
        CHECK(st == OCP_SUCCESS || st == OCP_ACCEPTABLE);
        CHECK_MSG(pts[i].safe ? e <= 1.0 : e > 1.0, "%.0f ft %.1f kt: E* %.3f", pts[i].ft,
                  pts[i].kt, e);
        landing_result_free(&res);
    }
    landing_destroy(l);
}

TEST(hv_diagram)
{
    /* autorot hv scenarios/helicopters/r22.json: the whole sweep, its key points today within
     * the sweep's resolution (a foot, half a knot), and their order; the S-58's for scale:
     * 12 ft, 355 ft, 36.5 kt at 84 ft. */
    const heli_params h = tk_r22();
    hv_def d;
    r22_hv_def(&d, &h);
    static hv_result r;
    CHECK(hv_compute(&d, &r) == 0);
    printf("  low hover %.1f ft, high hover %.1f ft, knee %.1f kt at %.1f ft (%d solves, %d "
           "failed)\n",
           units_ft(r.low_hover_m), units_ft(r.high_hover_m), units_kt(r.knee_speed_mps),
           units_ft(r.knee_height_m), r.n_solves, r.failed_solves);
    CHECK_NEAR(units_ft(r.low_hover_m), 10.9, 1.0);
    CHECK_NEAR(units_ft(r.high_hover_m), 208.8, 1.0);
    CHECK_NEAR(units_kt(r.knee_speed_mps), 23.8, 0.5);
    CHECK_NEAR(units_ft(r.knee_height_m), 50.0, 3.0);
    CHECK(r.low_hover_m < r.knee_height_m && r.knee_height_m < r.high_hover_m);
    CHECK(r.n_points >= 12 && r.failed_solves == 0);
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    if (world_system_init()) return 1;
    RUN(steady_autorotation_against_the_flight_manuals);
    RUN(powered_trim_and_power);
    RUN(rotor_decay_after_the_cut);
    RUN(hv_key_points_bracketed);
    RUN(hv_diagram);
    world_system_close();
    return TESTKIT_DONE();
}
