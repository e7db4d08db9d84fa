/* test_live_ghost_cli.c: `autorot replay --live-ghost` and `autorot sim --live-ghost` through
 * the executable (issue 12's headless determinism): two replays of the default scenario give
 * the same frames, telemetry and summary byte for byte (the deterministic planner: re-plans at
 * every 0.1 s of flight, each shown 0.1 s later, no clock in it); `sim --live-ghost` writes the
 * very telemetry the replay did; the physics' hash is the flight's without the live ghost; the
 * telemetry carries the gauge's columns only with --live-ghost; and the summary's live-ghost
 * keys say that the flight-test pilot never lost the safe landing (three flights with some 220
 * re-plans each: about 20 s). And five flights that crash (ctest's test_live_ghost_crashes):
 * no re-plan fails and the loss is named before the impact.
 */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, before any system header */
#include "testkit.h"

#include "cli_run.h"

#include <jansson.h>
#include <math.h>
#include <stdbool.h>

static char tmp[256];

/* The keys that are wall-clock times, and so differ run to run. */
static bool wall_key(const char *k)
{
    static const char *const keys[] = {"wall_time_s",  "render_wall_s",   "physics_wall_s",
                                       "fps_rendered", "optimal_solve_s", NULL};
    for (int i = 0; keys[i]; i++)
        if (strcmp(k, keys[i]) == 0) return true;
    return false;
}

static json_t *run_replay(const char *dir)
{
    char args[1200];
    snprintf(args, sizeof args,
             "replay scenarios/default.json --pilot flight-test --live-ghost --frames '%s' "
             "--size 160x90 --fps 2 --from 0",
             dir);
    cli_result *r = malloc(sizeof *r);
    cli_run(r, tmp, args);
    CHECK_MSG(r->status == 0, "autorot %s: exit %d: %s", args, r->status, r->err);
    free(r);
    char path[600];
    snprintf(path, sizeof path, "%s/summary.json", dir);
    json_error_t je;
    json_t *j = json_load_file(path, 0, &je);
    CHECK_MSG(j != NULL, "%s: %s", path, je.text);
    return j;
}

static bool same_file(const char *a, const char *b)
{
    size_t na = 0, nb = 0;
    char *x = cli_read_file(a, &na), *y = cli_read_file(b, &nb);
    const bool same = x && y && na == nb && memcmp(x, y, na) == 0;
    free(x);
    free(y);
    return same;
}

static double num(const json_t *j, const char *key)
{
    const json_t *v = json_object_get(j, key);
    CHECK_MSG(json_is_number(v), "key %s missing or not a number", key);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

TEST(two_replays_and_a_sim_the_same)
{
    char d1[300], d2[300], a[700], b[700];
    snprintf(d1, sizeof d1, "%s/f1", tmp);
    snprintf(d2, sizeof d2, "%s/f2", tmp);
    json_t *j1 = run_replay(d1), *j2 = run_replay(d2);
    if (!j1 || !j2) return;
    /* The summaries: every key but the wall-clock ones. */
    const char *k;
    json_t *v;
    int keys = 0;
    json_object_foreach(j1, k, v)
    {
        if (wall_key(k)) continue;
        keys++;
        CHECK_MSG(json_equal(v, json_object_get(j2, k)), "summary key %s differs", k);
    }
    CHECK(keys > 40);
    /* The frames (2 a second over the 22 s from the failure to the end, 25 s), and the
     * telemetry with the gauge's columns. */
    const int frames = (int)num(j1, "frames");
    CHECK(frames >= 45 && frames <= 60);
    for (int i = 0; i < frames; i++) {
        snprintf(a, sizeof a, "%s/frame_%05d.png", d1, i);
        snprintf(b, sizeof b, "%s/frame_%05d.png", d2, i);
        CHECK_MSG(same_file(a, b), "frame %d differs", i);
    }
    snprintf(a, sizeof a, "%s/telemetry.csv", d1);
    snprintf(b, sizeof b, "%s/telemetry.csv", d2);
    CHECK_MSG(same_file(a, b), "the telemetry differs");
    char *csv = cli_read_file(a, NULL);
    CHECK(
        csv &&
        strstr(
            csv,
            ",engine_failed,throttle,engine_rpm,e_star,plan_age_s,plan_status,plan_iterations\n"));
    CHECK(csv && strstr(csv, ",ok,")); /* rows with a current plan */
    free(csv);

    /* sim --live-ghost flies the same flight with the same planner: the same file. */
    char t3[400], args[1200];
    snprintf(t3, sizeof t3, "%s/sim.csv", tmp);
    snprintf(args, sizeof args,
             "sim scenarios/default.json --pilot flight-test --live-ghost --telemetry '%s'", t3);
    json_t *s3 = cli_run_json(tmp, args, 0, NULL, 0);
    CHECK_MSG(same_file(a, t3), "sim --live-ghost's telemetry is not the replay's");
    /* The physics' hash is the flight's: the flight-test pilot does not look at the ghost. */
    json_t *plain = cli_run_json(tmp, "sim scenarios/default.json --pilot flight-test", 0, NULL, 0);
    if (s3 && plain) {
        CHECK(json_equal(json_object_get(s3, "telemetry_hash"),
                         json_object_get(plain, "telemetry_hash")));
        CHECK(json_equal(json_object_get(s3, "telemetry_hash"),
                         json_object_get(j1, "telemetry_hash")));
        CHECK(json_object_get(plain, "live_ghost") == NULL);
        CHECK(json_equal(json_object_get(s3, "live_ghost_plans"),
                         json_object_get(j1, "live_ghost_plans")));
    }
    /* The live ghost's figures: a re-plan every 0.1 s from the failure to 1 s before the
     * touchdown (22.1 s: some 210 solved, the last second too short to plan), none failed,
     * a few Newton steps each from the shifted plan; E* at the first input about 0.29
     * (bench_hv_gauge's figure for this failure), the flight-test pilot's landing safe and the
     * safe landing never lost. */
    CHECK(num(j1, "live_ghost_plans") > 200 && num(j1, "live_ghost_plans") < 240);
    CHECK(num(j1, "live_ghost_plans_ok") > 190);
    CHECK(num(j1, "live_ghost_plans_failed") == 0);
    CHECK(num(j1, "live_ghost_iterations_per_plan") < 10);
    CHECK(num(j1, "live_ghost_unknown_s") == 0);
    /* Each plan shown 0.1 s after its state and replaced 0.1 s later: the gauge's age runs
     * from 0.1 to 0.2 s, evenly (to the histogram's millisecond). */
    CHECK_NEAR(num(j1, "live_ghost_age_p50_s"), 0.15, 0.002);
    CHECK_NEAR(num(j1, "live_ghost_age_p99_s"), 0.2, 0.002);
    CHECK_NEAR(num(j1, "e_star_at_first_input"), 0.29, 0.02);
    CHECK_NEAR(num(j1, "e_star_first_input_time_since_failure_s"), 0.5, 1e-9);
    CHECK(num(j1, "e_star_max") < 1.0);
    CHECK(json_is_null(json_object_get(j1, "safe_landing_lost")));
    CHECK(json_is_true(json_object_get(j1, "ghost")));
    json_decref(s3);
    json_decref(plain);
    json_decref(j1);
    json_decref(j2);
}

/* A scenario file in tmp: path's with its pilot's delay made delay_s and its helicopter's path
 * made absolute (the copy is not beside it). Returns 0. */
static int delayed_scenario(const char *path, double delay_s, char *out, size_t out_size)
{
    const char *src = getenv("AUTOROT_SOURCE_DIR");
    char full[700], heli[900];
    snprintf(full, sizeof full, "%s/%s", src ? src : ".", path);
    json_error_t je;
    json_t *j = json_load_file(full, 0, &je);
    CHECK_MSG(j != NULL, "%s: %s", full, je.text);
    if (!j) return -1;
    const char *slash = strrchr(full, '/');
    snprintf(heli, sizeof heli, "%.*s/%s", (int)(slash - full), full,
             json_string_value(json_object_get(j, "helicopter")));
    json_object_set_new(j, "helicopter", json_string(heli));
    json_object_set_new(j, "pilot_delay_s", json_real(delay_s));
    snprintf(out, out_size, "%s/delayed-%g.json", tmp, delay_s);
    const int rc = json_dump_file(j, out, 0);
    json_decref(j);
    CHECK(rc == 0);
    return rc;
}

TEST(crash_flights_name_the_loss_before_the_impact)
{
    /* `autorot sim --live-ghost` (the deterministic planner: a re-plan every 0.1 s of flight,
     * each shown 0.1 s later) over flights that crash from starts where a safe landing exists
     * (E* below 1 at the failure), whose states leave the landing problem's limits on the way
     * down: the keyboard dive (its pitch past -60 deg, the rotor unloaded), the late flare, the
     * lever held from the 600 ft hover (the rotor decaying below its floor), the flight-test
     * pilot 3 s late from the same hover (the gauge's pilot delay made 3 s: a safe landing
     * exists even so, and is lost in the flare), and the lever held in the R22's default flight
     * (skids). Every re-plan answers (none failed, none a bad state,
     * so the gauge is never unknown, and none ran to the 300-iteration limit), and the moment
     * the safe landing was lost is named at least 0.5 s before the impact: a plan is shown 0.1 s
     * after its state, and a pilot needs the scenarios' 0.5 s delay to react at all (measured
     * leads: the printed ones, 1.1 to 4.6 s). */
    char delayed[600];
    if (delayed_scenario("scenarios/hover-600ft.json", 3.0, delayed, sizeof delayed)) return;
    const struct {
        const char *scenario, *pilot;
    } flights[] = {
        {"tests/scenarios/dive-400ft.json", "schedule"},
        {"tests/scenarios/late-collective.json", "schedule"},
        {"scenarios/hover-600ft.json", "hold"},
        {delayed, "flight-test"},
        {"scenarios/r22/default.json", "hold"},
    };
    for (size_t i = 0; i < sizeof flights / sizeof flights[0]; i++) {
        char args[1000];
        snprintf(args, sizeof args, "sim '%s' --pilot %s --live-ghost", flights[i].scenario,
                 flights[i].pilot);
        json_t *j = cli_run_json(tmp, args, 0, NULL, 0);
        if (!j) continue;
        const json_t *lost = json_object_get(j, "safe_landing_lost");
        const json_t *td = json_object_get(j, "time_s"); /* null: no touchdown, a nose-over */
        const double impact = json_is_number(td) ? json_number_value(td)
                                                 : num(j, "end_time_s") - num(j, "failure_time_s");
        const double t_lost =
            json_number_value(json_object_get(lost, "time_since_failure_s")); /* 0 if none */
        printf("%s (%s): %s; %.0f plans, %.0f ok, %.0f lost by the bound, %.0f failed, "
               "%.1f iterations a plan, at most %.0f; E* first %.3f; lost %.2f s after the "
               "failure, the impact at %.2f s\n",
               flights[i].scenario, flights[i].pilot,
               json_string_value(json_object_get(j, "verdict")), num(j, "live_ghost_plans"),
               num(j, "live_ghost_plans_ok"), num(j, "live_ghost_plans_lost"),
               num(j, "live_ghost_plans_failed"), num(j, "live_ghost_iterations_per_plan"),
               num(j, "live_ghost_iterations_max"), num(j, "e_star_first"), t_lost, impact);
        CHECK_STR(json_string_value(json_object_get(j, "verdict")), "crash");
        CHECK(num(j, "live_ghost_plans_failed") == 0 && num(j, "live_ghost_plans_bad_state") == 0);
        CHECK(num(j, "live_ghost_unknown_s") == 0);
        CHECK(num(j, "live_ghost_iterations_max") < 300);
        CHECK(num(j, "e_star_first") < 1.0);
        CHECK_MSG(json_is_object(lost), "%s: the loss is not named", flights[i].scenario);
        CHECK(t_lost > 0.0 && t_lost <= impact - 0.5);
        json_decref(j);
    }
}

int main(int argc, char **argv)
{
    TESTKIT_ONLY(argc, argv);
    snprintf(tmp, sizeof tmp, "/tmp/autorot-live-ghost-cli-XXXXXX");
    if (!mkdtemp(tmp)) return 1;
    RUN(two_replays_and_a_sim_the_same);
    RUN(crash_flights_name_the_loss_before_the_impact);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmp);
    if (system(cmd)) return 1;
    return TESTKIT_DONE();
}
