/* test_debrief: the flare debrief on the model, from the 600 ft hover failure
 * (scenarios/hover-600ft.json), one optimal landing (the ghost's problem) solved once and
 * compared with four flights:
 * - the optimum's own flare: its collective first rises with the cyclic flare near 80-100 ft,
 *   falls back to the lower stop and then pulls; the detector takes that last pull;
 * - the optimal pilot tracks the optimum: its flare starts where the optimum's does;
 * - the paper's conclusion 2 (Okuno et al. 1991, Figs. 10-11): the test pilot's collective
 *   flare started higher and earlier than the optimum's and its touchdown was harder, because
 *   the early pull spends the rotor's energy before the cushion. The shipped flight-test pilot
 *   of this scenario (its rule, input/pilot_flight_test.c, with the scenario's 60 ft pull)
 *   starts its collective flare higher and earlier than the optimum, lands harder than the
 *   optimum and than the same pilot pulling at the default 35 ft, with less rotor speed left;
 * - the same pilot pulling at 35 ft (or 1.5 s to the ground): still harder than the optimum
 *   (it pulls only to 12 deg). Its collective flare starts about 6 ft lower than the
 *   optimum's (docs/debrief.md, "Conclusion 2").
 */
#define _POSIX_C_SOURCE 200809L
#include "testkit.h"

#include <stdlib.h>

#include "app/debrief/flare_debrief_internal.h" /* white-box: the flights' figures */
#include "app/run/app_pilot.h"
#include "input/pilots.h"
#include "sim/model/units.h"
#include "sim/world/session.h"

/* Flies sc with pl at 100 rows a second and adds it to the debrief. */
static void fly_and_add(flare_debrief *d, const scenario *sc, pilot *pl, const char *label)
{
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.pilot = pl;
    sd.telemetry_every = 10;
    telemetry_rows k = {0};
    sd.on_row = telemetry_rows_keep;
    sd.row_ctx = &k;
    char msg[256];
    session *s = session_create(&sd, msg, sizeof msg);
    CHECK_MSG(s != NULL, "%s", msg);
    if (!s) return;
    CHECK(session_run(s) == SESSION_DONE);
    CHECK(!k.oom);
    const int rc =
        flare_debrief_add(d, label, k.rows, k.n, session_get_summary(s), msg, sizeof msg);
    CHECK_MSG(rc == 0, "%s", msg);
    session_destroy(s);
    telemetry_rows_free(&k);
}

static void print_flare(const char *label, const flare_figures *f, double om0)
{
    printf("  %-22s collective flare %5.1f ft %4.2f s before TD (rotor %5.1f %%), peak %4.1f deg; "
           "cyclic %5.1f ft; TD %4.1f ft/s E %.2f %s, rotor %4.1f %%\n",
           label, units_ft(f->collective_start.height_m), f->collective_start.before_touchdown_s,
           100.0 * f->collective_start.rotor_rad_s / om0, units_deg(f->collective_peak_rad),
           units_ft(f->cyclic_start.height_m), f->touchdown.w_mps / UNITS_MPS_PER_FPS,
           f->graded.ellipse, touchdown_verdict_name(f->graded.verdict),
           100.0 * f->touchdown.rotor_rad_s / om0);
}

TEST(hover_600ft_conclusion_2)
{
    scenario *sc = malloc(sizeof *sc);
    file_error ferr;
    CHECK(scenario_load("scenarios/hover-600ft.json", sc, &ferr) == 0);
    app_optimal opt;
    app_optimal_solve(&opt, sc, MODEL_AERO_MODIFIED, true);
    CHECK_MSG(opt.usable, "%s", opt.message);
    if (!opt.usable) {
        app_optimal_free(&opt);
        free(sc);
        return;
    }
    CHECK(world_system_init() == 0);
    char msg[256];
    flare_debrief *d =
        flare_debrief_create(sc, &opt.so.landing.traj, opt.so.height_at_failure_m, msg, sizeof msg);
    CHECK(d != NULL);
    if (!d) {
        app_optimal_free(&opt);
        free(sc);
        return;
    }
    const flare_figures *o = &d->optimal;

    /* The optimum's flare is its last pull, from the lower stop (2 deg) below 60 ft, not the
     * rise that goes with its cyclic flare higher up; it pulls to the blade-stall limit, most
     * of the 2-18 deg travel (Fig. 12). */
    CHECK(o->collective_found && o->cyclic_found);
    CHECK(units_ft(o->collective_start.height_m) < 60.0);
    CHECK_NEAR(units_deg(o->collective_start.collective_rad), 2.0, 0.5);
    CHECK(units_deg(o->collective_peak_rad) > 15.0);
    CHECK(o->cyclic_start.height_m > 2.0 * o->collective_start.height_m);

    model m;
    model_opts mo = {.aero = MODEL_AERO_MODIFIED};
    model_init(&m, &sc->heli, sc->air_density_kg_m3, &mo);
    pilot pl;
    /* 0: the same pilot pulling at the default 35 ft; 1: the shipped flight-test pilot (the
     * scenario's 60 ft pull); 2: the optimal pilot. */
    CHECK(units_ft(sc->flight_test.pull_height_m) > 59.0);
    scenario_flight_test late = sc->flight_test;
    late.pull_height_m = 35.0 * UNITS_M_PER_FT;
    CHECK(pilot_flight_test_create(&pl, &late, &m, msg, sizeof msg) == 0);
    fly_and_add(d, sc, &pl, "pull at 35 ft");
    pilot_destroy(&pl);
    CHECK(pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, sizeof msg) == 0);
    fly_and_add(d, sc, &pl, "flight-test pilot");
    pilot_destroy(&pl);
    CHECK(pilot_optimal_create(&pl, &opt.so.landing.traj, opt.so.height_at_failure_m, &sc->heli,
                               msg, sizeof msg) == 0);
    fly_and_add(d, sc, &pl, "optimal pilot");
    pilot_destroy(&pl);
    if (d->n_flights != 3) goto done;

    printf("from the 600 ft hover failure:\n");
    const double om0 = sc->heli.rotor_speed_rad_s;
    print_flare("optimal", o, om0);
    for (int i = 0; i < 3; i++) print_flare(d->flights[i].label, &d->flights[i].figures, om0);
    const flare_figures *ship = &d->flights[0].figures /* the 35 ft pull */,
                        *ft = &d->flights[1].figures /* the shipped, early pull */,
                        *op = &d->flights[2].figures;
    for (int i = 0; i < 3; i++) CHECK(d->flights[i].figures.collective_found);

    /* Conclusion 2: the early collective flare starts higher and earlier than the optimum's
     * (by more than the 2 ft and 0.1 s the words call the same) ... */
    CHECK(ft->collective_start.height_m > o->collective_start.height_m + 10.0 * UNITS_M_PER_FT);
    CHECK(ft->collective_start.before_touchdown_s > o->collective_start.before_touchdown_s + 1.0);
    /* ... and lands harder: outside the ellipse the optimum lands well inside, and harder than
     * the same pilot pulling later, with less rotor speed left (the rotor energy it spent
     * before the cushion). */
    CHECK(ft->graded.ellipse > 1.0 && o->graded.ellipse < 0.5);
    CHECK(ft->touchdown.w_mps > o->touchdown.w_mps);
    CHECK(ft->graded.ellipse > ship->graded.ellipse + 0.1);
    CHECK(ft->touchdown.rotor_rad_s < ship->touchdown.rotor_rad_s);
    CHECK(strstr(d->flights[1].words, "higher and") != NULL &&
          strstr(d->flights[1].words, "earlier than the optimum's") != NULL);

    /* The later pull: still harder than the optimum (it pulls only to 12 deg), softer than the
     * early one. */
    CHECK(ship->graded.ellipse > o->graded.ellipse + 0.3);
    CHECK(ship->touchdown.w_mps > o->touchdown.w_mps + 1.0 * UNITS_MPS_PER_FPS);

    /* The optimal pilot pulls where the optimum does: within 3 ft (the detector's 2 ft and the
     * tracking's centimetres), and lands inside the ellipse. */
    CHECK_NEAR(units_ft(op->collective_start.height_m), units_ft(o->collective_start.height_m),
               3.0);
    CHECK(op->graded.verdict == TOUCHDOWN_SAFE);
done:
    flare_debrief_destroy(d);
    world_system_close();
    app_optimal_free(&opt);
    free(sc);
}

int main(void)
{
    RUN(hover_600ft_conclusion_2);
    return TESTKIT_DONE();
}
