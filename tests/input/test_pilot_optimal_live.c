/* test_pilot_optimal_live: the live optimal pilot (input/pilot_optimal.c re-planning with a
 * deterministic planner, issue 12 item 6) on the shipped failure with the narrowest margin,
 * scenarios/level-40kt-100ft.json (40 kt at 100 ft, next to the H-V knee: the first plan's E* is
 * 0.79, the others shipped are 0.29). Asserted: it re-plans through the flight (a plan every
 * 0.1 s until 1.5 s before the touchdown: over 30 good plans in its 5.5 s, none failed), its
 * first plan is a safe landing (E* <= 1), it lands safe with the rotor at least 3 points above
 * the S-58's 70 % touchdown minimum, and a second flight is the same bit for bit (the
 * session's telemetry hash over every step, and the same plans). The other shipped landings
 * are tests/app's (sim and replay --pilot optimal) and the whole table bench_optimal_pilot's,
 * but for the longest glide, scenarios/hover-600ft.json, whose rotor margin was the narrowest,
 * and the short flare at 50 ft, tests/scenarios/level-40kt-50ft.json, the hardest in scope. */
#include "testkit.h"

#include "input/pilots.h"
#include "optimal/optimal_testkit.h"
#include "sim/model/units.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/world/session.h"

typedef struct flight {
    touchdown_result td;
    uint64_t hash;
    pilot_optimal_stats st;
    bool flown;
} flight;

static void fly(const scenario *sc, flight *f)
{
    memset(f, 0, sizeof *f);
    pilot pl;
    session *s = tk_live_session(sc, &pl);
    if (!s) return;
    CHECK(session_run(s) == SESSION_DONE);
    f->td = session_get_summary(s)->touchdown;
    f->hash = session_get_summary(s)->telemetry_hash;
    CHECK(pilot_optimal_stats_get(&pl, &f->st) == 0);
    f->flown = true;
    session_destroy(s);
    pilot_destroy(&pl);
}

/* The item's criterion for a failure in scope: its first plan a safe landing (E* in
 * (first_e_min, 1]), the touchdown safe, the rotor at least 3 points above the touchdown
 * minimum. */
static void check_in_scope_landing(const scenario *sc, const flight *a, double first_e_min)
{
    const heli_params *p = &sc->heli;
    const double rotor_pts =
        100.0 * (a->td.omega_rad_s / p->rotor_speed_rad_s - p->touchdown_rotor_min_ratio);
    CHECK_MSG(a->st.first_e_star > first_e_min && a->st.first_e_star <= 1.0, "first E* %.3f",
              a->st.first_e_star);
    CHECK_MSG(a->td.verdict == TOUCHDOWN_SAFE, "%s: %s", touchdown_verdict_name(a->td.verdict),
              a->td.reason);
    CHECK_MSG(rotor_pts >= 3.0, "the rotor %.1f points above the touchdown minimum", rotor_pts);
}

TEST(lands_at_the_knee_with_rotor_margin_and_twice_the_same)
{
    scenario *sc = tk_scenario("scenarios/level-40kt-100ft.json");
    if (!sc) return;
    flight a, b;
    fly(sc, &a);
    if (a.flown) {
        /* The bench's figures (docs/model-notes.md): E* 0.794, then 41 plans; E 0.95 at
         * 22.9 kt and 3.4 ft/s, the rotor 5.7 points above the minimum. */
        check_in_scope_landing(sc, &a, 0.0);
        CHECK_MSG(a.st.plans > 30 && a.st.failed == 0, "%d plans, %d failed", a.st.plans,
                  a.st.failed);
        CHECK(a.td.ellipse <= 1.0);
    }
    fly(sc, &b);
    if (a.flown && b.flown) {
        CHECK_MSG(a.hash == b.hash, "telemetry hash %016llx then %016llx",
                  (unsigned long long)a.hash, (unsigned long long)b.hash);
        CHECK(a.st.plans == b.st.plans && a.st.last_e_star == b.st.last_e_star);
    }
    free(sc);
}

/* The longest glide shipped (a hover failure at 600 ft, 14 s to the touchdown): its rotor had
 * the narrowest margin of the shipped landings (72.6 %, 2.6 points, before the rotor-speed
 * floor's gain went from 2 to 12). The bench's figures: E 0.34, the rotor 4.2 points above. */
TEST(lands_the_long_glide_with_rotor_margin)
{
    scenario *sc = tk_scenario("scenarios/hover-600ft.json");
    if (!sc) return;
    flight a;
    fly(sc, &a);
    if (a.flown) check_in_scope_landing(sc, &a, 0.0);
    free(sc);
}

/* The hardest landing in scope: 40 kt at 50 ft (first plan E* 0.89), whose 20 deg flare the
 * plan holds down to 12 ft. It landed hard (E 1.18, 27 kt, -2 deg) until the tail-wheel cap
 * yielded to the plan at or above its height. The bench's figures: E 0.95 at 24.1 kt and
 * 2.4 ft/s, the rotor 5.0 points above the minimum. */
TEST(lands_the_short_flare_at_50_ft)
{
    scenario *sc = tk_scenario("tests/scenarios/level-40kt-50ft.json");
    if (!sc) return;
    flight a;
    fly(sc, &a);
    if (a.flown) {
        check_in_scope_landing(sc, &a, 0.8);
        /* Not nose-down: the floor commands 3 deg in the last 3 m; a degree below level is the
         * attitude loop's lag at most (it was -2 deg when it landed hard). */
        CHECK_MSG(a.td.pitch_rad >= -1.0 * UNITS_RAD_PER_DEG, "pitch %.1f deg at the touchdown",
                  a.td.pitch_rad / UNITS_RAD_PER_DEG);
    }
    free(sc);
}

int main(void)
{
    if (world_system_init()) return 1;
    RUN(lands_at_the_knee_with_rotor_margin_and_twice_the_same);
    RUN(lands_the_long_glide_with_rotor_margin);
    RUN(lands_the_short_flare_at_50_ft);
    world_system_close();
    return TESTKIT_DONE();
}
