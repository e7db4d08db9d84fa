/* test_pilot_optimal_r22: the live optimal pilot (input/pilot_optimal.c, re-planning with the
 * deterministic planner, as test_pilot_optimal_live flies the S-58) lands the light trainer
 * (scenarios/r22/, scenarios/helicopters/r22.json on skids) safely from every shipped failure
 * outside its unsafe region (its H-V diagram at 1370 lb and sea level: low hover 11 ft, high hover
 * 209 ft, knee 24 kt at 50 ft), with its first plan safe and the rotor at least 3 points above the
 * 70 % touchdown minimum; the verdict is the one judged for skids, so the guard never touched and
 * nothing crashed in the ground run. Inside the region (hover-30ft, hover-100ft) the optimum
 * itself is unsafe: out of scope.
 *
 *   test_pilot_optimal_r22 hover_300ft level_40kt_100ft   the two nearest the region's edge
 *                            (landing E 0.74 and 0.42; ctest test_pilot_optimal_r22)
 *   test_pilot_optimal_r22 -hover_300ft -level_40kt_100ft the four long glides (ctest
 *                            test_pilot_optimal_r22_glides, label heavy: the live pilot's code
 *                            runs under ASan in test_pilot_optimal_live and here) */
#include "testkit.h"

#include "input/pilots.h"
#include "optimal/optimal_testkit.h"
#include "sim/model/units.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/world/session.h"

static void lands_safely(const char *path)
{
    scenario *sc = tk_scenario(path);
    if (!sc) return;
    CHECK(sc->heli.gear_kind == HELI_GEAR_SKIDS);
    pilot pl;
    session *s = tk_live_session(sc, &pl);
    if (!s) {
        free(sc);
        return;
    }
    CHECK(session_run(s) == SESSION_DONE);
    {
        const session_summary *sum = session_get_summary(s);
        const touchdown_result *td = &sum->touchdown;
        pilot_optimal_stats st;
        CHECK(pilot_optimal_stats_get(&pl, &st) == 0);
        const double rotor_pts = 100.0 * (td->omega_rad_s / sc->heli.rotor_speed_rad_s -
                                          sc->heli.touchdown_rotor_min_ratio);
        printf("  %s: %s (%s), E %.3f, %.1f kt, %.1f ft/s, pitch %.1f deg, rotor %.1f %% (+%.1f), "
               "ground run %.1f m; first plan E* %.3f, %d plans, %d failed\n",
               path, touchdown_verdict_name(td->verdict), td->reason, td->ellipse,
               units_kt(td->u_mps), td->w_mps / UNITS_MPS_PER_FPS, units_deg(td->pitch_rad),
               100.0 * td->omega_rad_s / sc->heli.rotor_speed_rad_s, rotor_pts, sum->ground_run_m,
               st.first_e_star, st.plans, st.failed);
        CHECK_MSG(st.first_e_star <= 1.0, "first E* %.3f", st.first_e_star);
        CHECK_MSG(td->verdict == TOUCHDOWN_SAFE, "%s: %s", touchdown_verdict_name(td->verdict),
                  td->reason);
        CHECK_MSG(rotor_pts >= 3.0, "the rotor %.1f points above the touchdown minimum", rotor_pts);
        /* A failed re-plan keeps the plan flown (one in 255 and 292 in the longest glides). */
        CHECK_MSG(st.failed * 50 <= st.plans, "%d of %d plans failed", st.failed, st.plans);
        session_destroy(s);
    }
    pilot_destroy(&pl);
    free(sc);
}

/* Nearest the high-hover point (209 ft): the dive for speed; its first plan E* 0.105, landed at
 * E 0.74 (6.2 ft/s, 7 kt: the pilot's rotor-speed floor takes the collective off in the last
 * foot, docs/model-notes.md). */
TEST(hover_300ft)
{
    lands_safely("scenarios/r22/hover-300ft.json");
}

/* Near the knee (24 kt at 50 ft): first plan E* 0.061, landed at E 0.42 (4.6 ft/s, 6 kt). */
TEST(level_40kt_100ft)
{
    lands_safely("scenarios/r22/level-40kt-100ft.json");
}

TEST(default_70kt_400ft)
{
    lands_safely("scenarios/r22/default.json");
}

TEST(hover_600ft)
{
    lands_safely("scenarios/r22/hover-600ft.json");
}

TEST(level_60kt_500ft)
{
    lands_safely("scenarios/r22/level-60kt-500ft.json");
}

TEST(climb_60kt)
{
    lands_safely("scenarios/r22/climb-60kt.json");
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    if (world_system_init()) return 1;
    RUN(hover_300ft);
    RUN(level_40kt_100ft);
    RUN(default_70kt_400ft);
    RUN(hover_600ft);
    RUN(level_60kt_500ft);
    RUN(climb_60kt);
    world_system_close();
    return TESTKIT_DONE();
}
