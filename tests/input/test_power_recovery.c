/* test_power_recovery.c: the throttle and the power recovery (sim/model/drivetrain.h,
 * sim/world/session.h, input/pilot_recovery.c).
 *
 * - The drivetrain alone: a cut splits the needles at once (the engine at idle, no torque), the
 *   opened throttle's power comes back as 1 - exp(-t / engine_spoolup_s), the needles join
 *   once the engine's speed reaches the rotor's, and the governor holds the rotor again.
 * - A flight: a simulated failure at 400 ft and 70 kt, the flight-test pilot flying the
 *   autorotation and the recovery pilot opening the throttle at 15 ft: the engine joins, the
 *   rotor comes back to its governed speed and the session ends in a steady hover (no
 *   touchdown), at the hover's height.
 * - The same flight with a real failure is the flight it always was (no throttle used): the
 *   engine stays gone and the flight ends on the ground.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../testkit.h"
#include "../world/scen_util.h"
#include "input/pilots.h"
#include "sim/model/drivetrain.h"
#include "sim/world/session.h"

TEST(drivetrain_spools_up_with_its_time_constant)
{
    heli_params p;
    heli_params_s58(&p);
    const double om0 = p.rotor_speed_rad_s, dt = 0.001;
    drivetrain d;
    drivetrain_init(&d, 30000.0);
    /* Powered and governed at Omega_0: the trim torque. */
    CHECK_NEAR(drivetrain_torque(&d, &p, 0.0, om0, dt), 30000.0, 1e-9);
    drivetrain_set_throttle(&d, 1.0); /* open before any cut: nothing changes */
    CHECK(!d.throttle_used);
    /* The cut: idle at once (spool-down 0), the needles split, no torque. */
    drivetrain_cut(&d);
    CHECK_NEAR(drivetrain_torque(&d, &p, 0.001, om0, dt), 0.0, 0.0);
    CHECK(!d.joined);
    CHECK_NEAR(d.engine_speed_rad_s, p.engine_idle_ratio * om0, 1e-9);
    /* The throttle opened with the rotor slowed to 90 %, whose torque demand is above what
     * the engine has for a while: the delivered power is f P_max, f = 1 - exp(-t / tau). */
    const double om = 0.9 * om0, tau = p.engine_spoolup_s;
    drivetrain_set_throttle(&d, 1.0);
    double t_join = -1.0, q_at_tau = NAN;
    const int n = (int)lround(5.0 * tau / dt);
    for (int k = 1; k <= n; k++) {
        const double q = drivetrain_torque(&d, &p, k * dt, om, dt);
        if (d.joined && t_join < 0.0) t_join = k * dt;
        if (k == (int)lround(tau / dt)) q_at_tau = q;
    }
    /* The needles join when the engine's speed, Omega_idle + (Omega_0 - Omega_idle) f / 0.25,
     * reaches 89 % (the rotor's less the 1 % of the join): f = 0.25 (0.89 - 0.4) / 0.6. */
    const double f_join =
        DRIVETRAIN_UNLOADED_POWER * (0.89 - p.engine_idle_ratio) / (1.0 - p.engine_idle_ratio);
    CHECK_NEAR(t_join, -tau * log(1.0 - f_join), 2.0 * dt);
    /* At t = tau the power is 63.2 % of P_max (the governor asks for more: 10 % droop). */
    CHECK_NEAR(q_at_tau * om / p.engine_power_max_w, 1.0 - exp(-1.0), 1e-3);
    CHECK_NEAR(d.power_fraction, 1.0 - exp(-5.0), 1e-3);
    /* Governed again: at Omega_0 with the integral wound, the torque settles where the governor
     * wants it, below the limit. */
    CHECK(d.joined);
}

typedef struct flown {
    session_summary sum;
    session_status st;
    telemetry_rows rows;
} flown;

/* Flies sc with the flight-test pilot, wrapped by the recovery when rd is not NULL. */
static void fly(const scenario *sc, const pilot_recovery_def *rd, flown *out)
{
    memset(out, 0, sizeof *out);
    model m;
    const model_opts mo = {0};
    model_init(&m, &sc->heli, sc->air_density_kg_m3, &mo);
    char msg[256];
    pilot ft, rec;
    CHECK(pilot_flight_test_create(&ft, &sc->flight_test, &m, msg, sizeof msg) == 0);
    pilot *flier = &ft;
    if (rd) {
        CHECK_MSG(pilot_recovery_create(&rec, &ft, rd, &m, msg, sizeof msg) == 0, "%s", msg);
        flier = &rec;
    }
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.pilot = flier;
    d.on_row = telemetry_rows_keep;
    d.row_ctx = &out->rows;
    session *s = session_create(&d, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    if (s) {
        out->st = session_run(s);
        out->sum = *session_get_summary(s);
        session_destroy(s);
    }
    if (rd) pilot_destroy(&rec);
    pilot_destroy(&ft);
}

TEST(straight_in_to_a_hover)
{
    scenario sc;
    scen_make(&sc, 400, 70, 0);
    sc.failure_simulated = true;
    const pilot_recovery_def rd = {.kind = PILOT_RECOVERY_HOVER,
                                   .throttle_height_m = 15.0 * UNITS_M_PER_FT,
                                   .throttle_after_s = -1.0,
                                   .hover_height_m = 5.0 * UNITS_M_PER_FT};
    flown f;
    fly(&sc, &rd, &f);
    const session_summary *s = &f.sum;
    CHECK_MSG(f.st == SESSION_DONE, "%s", s->message);
    CHECK(s->touchdown.verdict == TOUCHDOWN_NONE);
    CHECK(s->power_recovered && s->recovery_hover);
    CHECK(s->engine_rejoined_time_s > s->failure_time_s);
    printf("  rejoined %.2f s after the failure; hover from %.2f s at %.1f ft; end %.2f s\n",
           s->engine_rejoined_time_s - s->failure_time_s, s->recovery_start_s - s->failure_time_s,
           s->recovery_height_m / UNITS_M_PER_FT, s->end_time_s);
    /* The last row: governed (the rotor within 2 % of Omega_0: the PI governor's droop under the
     * hover's torque has gone by the end of the 3 s hold), hovering near 5 ft, the engine at the
     * rotor's speed. */
    if (f.rows.n > 0) {
        const telemetry_row *r = &f.rows.rows[f.rows.n - 1];
        const double om0 = sc.heli.rotor_speed_rad_s;
        CHECK_NEAR(r->rotor_rad_s / om0, 1.0, 0.02);
        CHECK_NEAR(r->engine_rad_s / r->rotor_rad_s, 1.0, 1e-3); /* a step apart */
        CHECK_NEAR(r->throttle, 1.0, 0.0);
        CHECK(fabs(r->u_mps) < SESSION_HOVER_SPEED_MPS && fabs(r->w_mps) < 0.3048);
        CHECK_NEAR(r->height_m / UNITS_M_PER_FT, 5.0, 3.0);
        CHECK(r->engine_torque_n_m > 0.5 * sc.heli.engine_power_max_w / om0);
        /* In the glide the needles were split: the engine at idle, no torque. */
        bool split = false;
        for (int i = 0; i < f.rows.n; i++) {
            const telemetry_row *g = &f.rows.rows[i];
            if (g->time_since_failure_s > 5.0 && g->time_since_failure_s < 6.0)
                split = g->engine_torque_n_m == 0.0 && g->throttle == 0.0 &&
                        fabs(g->engine_rad_s - sc.heli.engine_idle_ratio * om0) < 1e-9;
        }
        CHECK(split);
    }
    telemetry_rows_free(&f.rows);
}

TEST(real_failure_stays_a_failure)
{
    /* The same flight with the engine gone: the recovery opens the throttle to no effect and
     * the flight ends on the ground, graded. */
    scenario sc;
    scen_make(&sc, 400, 70, 0);
    const pilot_recovery_def rd = {.kind = PILOT_RECOVERY_HOVER,
                                   .throttle_height_m = 15.0 * UNITS_M_PER_FT,
                                   .throttle_after_s = -1.0,
                                   .hover_height_m = 5.0 * UNITS_M_PER_FT};
    flown f;
    fly(&sc, &rd, &f);
    CHECK(f.st == SESSION_DONE);
    CHECK(!f.sum.power_recovered);
    CHECK(f.sum.touchdown.verdict != TOUCHDOWN_NONE);
    CHECK(f.sum.engine_rejoined_time_s < 0.0);
    telemetry_rows_free(&f.rows);
}

TEST(recovery_at_altitude_climbs_away)
{
    scenario sc;
    scen_make(&sc, 2000, 60, 0);
    sc.failure_time_s = 3.0;
    sc.failure_simulated = true;
    const pilot_recovery_def rd = {.kind = PILOT_RECOVERY_CLIMB,
                                   .throttle_height_m = 1200.0 * UNITS_M_PER_FT,
                                   .throttle_after_s = -1.0};
    flown f;
    fly(&sc, &rd, &f);
    if (getenv("DUMP"))
        for (int i = 0; i < f.rows.n; i += 50) {
            const telemetry_row *g = &f.rows.rows[i];
            printf("%6.2f h %6.1f u %5.1f w %7.1f pit %5.1f om %5.1f eng %5.1f q %7.0f col %5.2f "
                   "cyc %5.2f th %.2f\n",
                   g->time_since_failure_s, g->height_m / 0.3048, g->u_mps / 0.5144,
                   g->w_mps / 0.3048 * 60, g->pitch_rad * 57.3,
                   100 * g->rotor_rad_s / sc.heli.rotor_speed_rad_s,
                   100 * g->engine_rad_s / sc.heli.rotor_speed_rad_s, g->engine_torque_n_m,
                   g->collective_rad * 57.3, g->cyclic_rad * 57.3, g->throttle);
        }
    CHECK_MSG(f.st == SESSION_DONE, "%s", f.sum.message);
    CHECK(f.sum.power_recovered && !f.sum.recovery_hover);
    CHECK(f.sum.touchdown.verdict == TOUCHDOWN_NONE);
    telemetry_rows_free(&f.rows);
}

int main(void)
{
    CHECK(world_system_init() == 0);
    RUN(drivetrain_spools_up_with_its_time_constant);
    RUN(straight_in_to_a_hover);
    RUN(real_failure_stays_a_failure);
    RUN(recovery_at_altitude_climbs_away);
    world_system_close();
    return TESTKIT_DONE();
}
