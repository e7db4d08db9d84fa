/* bench/optimal/optimal_pilot: the optimal pilot's landings (issue 12 item 6), as a table.
 *
 * For each failure: the ghost (scenario_optimal_solve, the rate-limited optimum from the
 * failure, as `autorot sim --pilot optimal` solves it), then a flight by the live optimal pilot
 * (input/pilots.h: re-planning from its own state with a deterministic planner, every 0.1 s of
 * flight time, each plan flown 0.1 s after its state), or with --open-loop by the pilot tracking
 * the ghost alone (before issue 12). Printed per flight, as a Markdown table: the ghost's E, the
 * first live plan's E* (the planner's landing from the failure state; the item's criterion: the
 * pilot must land safe with the rotor 3 points above the touchdown minimum wherever it is
 * <= 1), the verdict, E at the touchdown, the rotor speed there (% of nominal and points above
 * the helicopter's touchdown minimum), the rate of descent, the forward speed and the attitude,
 * the plans taken and the re-plans that failed. Then the count of failures in scope (first
 * plan E* <= 1) that meet the criterion.
 *
 * The failures: every scenario named on the command line (default: the shipped ones,
 * the scenarios directory's JSON files, run from the source tree's root), and with --grid a grid of
 * level failures (scenarios/default.json's helicopter, weight and pilot delay; failure 1 s after
 * the start) at 0-100 kt and 50-1000 ft, the H-V diagram's safe side and around its boundary
 * (`autorot hv`: low hover 12 ft, knee 36 kt at 85 ft, high hover about 440 ft): which of them are
 * in scope is the first plan's to say. All figures are deterministic (the same on any machine, run
 * to run); the wall time per flight is printed for scale only.
 */
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "input/pilots.h"
#include "sim/base/clock.h"
#include "sim/model/units.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/world/session.h"

/* The criterion's margin: the rotor at touchdown this far above the touchdown minimum. */
#define MARGIN_POINTS 3.0

typedef struct row {
    double ghost_e, first_e;
    const char *verdict;
    double e, rotor_pct, margin_pts, sink_fps, fwd_kt, pitch_deg;
    pilot_optimal_stats st;
    double wall_s;
    char note[160];
} row;

/* One flight of sc. Returns 0, or -1 with row->note saying why there is no flight. */
static int fly(const scenario *sc, bool open_loop, row *r)
{
    memset(r, 0, sizeof *r);
    r->ghost_e = r->first_e = -1.0;
    r->verdict = "-";
    const double t0 = clock_monotonic_s();
    scenario_optimal_def sd;
    scenario_optimal_def_default(&sd);
    scenario_optimal so;
    char msg[512];
    const ocp_status os = scenario_optimal_solve(sc, &sd, &so, msg, sizeof msg);
    if (os != OCP_SUCCESS && os != OCP_ACCEPTABLE) {
        snprintf(r->note, sizeof r->note, "no ghost: %.140s", msg);
        scenario_optimal_free(&so);
        return -1;
    }
    r->ghost_e = so.landing.ocp.objective;
    if (!so.rate_limited) snprintf(r->note, sizeof r->note, "ghost unlimited (fallback)");
    planner_def pd;
    pilot_optimal_planner_def(&pd, sc, MODEL_AERO_MODIFIED);
    pilot pl;
    const int prc = pilot_optimal_live_create(&pl, &so.landing.traj, so.height_at_failure_m,
                                              &sc->heli, open_loop ? NULL : &pd, msg, sizeof msg);
    scenario_optimal_free(&so);
    if (prc) {
        snprintf(r->note, sizeof r->note, "no pilot: %.140s", msg);
        return -1;
    }
    session_def d;
    session_def_default(&d);
    d.sc = sc;
    d.pilot = &pl;
    d.telemetry_every = 0;
    session *s = session_create(&d, msg, sizeof msg);
    if (!s) {
        snprintf(r->note, sizeof r->note, "no session: %.140s", msg);
        pilot_destroy(&pl);
        return -1;
    }
    session_run(s);
    const session_summary *sum = session_get_summary(s);
    const touchdown_result *td = &sum->touchdown;
    const heli_params *p = &sc->heli;
    r->verdict = td->verdict == TOUCHDOWN_NONE ? "none" : touchdown_verdict_name(td->verdict);
    r->e = td->ellipse;
    r->rotor_pct = 100.0 * td->omega_rad_s / p->rotor_speed_rad_s;
    r->margin_pts = r->rotor_pct - 100.0 * p->touchdown_rotor_min_ratio;
    r->sink_fps = units_ft(td->w_mps);
    r->fwd_kt = units_kt(td->u_mps);
    r->pitch_deg = units_deg(td->pitch_rad);
    pilot_optimal_stats_get(&pl, &r->st);
    r->first_e = r->st.first_e_star;
    if (sum->message[0]) snprintf(r->note, sizeof r->note, "%.150s", sum->message);
    session_destroy(s);
    pilot_destroy(&pl);
    r->wall_s = clock_monotonic_s() - t0;
    return 0;
}

typedef struct tally {
    int in_scope, meet, flights;
} tally;

static void print_row(const char *name, const row *r, bool open_loop, tally *t)
{
    /* In scope: the first live plan's E* (the open-loop pilot has none: the ghost's E). */
    const double e_scope = open_loop ? r->ghost_e : r->first_e;
    const bool scope = e_scope >= 0.0 && e_scope <= 1.0;
    const bool meet = !strcmp(r->verdict, "safe") && r->margin_pts >= MARGIN_POINTS;
    t->flights++;
    t->in_scope += scope;
    t->meet += scope && meet;
    printf("| %s | %.3f | %.3f | %.3f at %.1f s | %s | %.3f | %.1f | %+.1f | %.1f | %.1f | %.1f | "
           "%d/%d | %s | %.0f | %s |\n",
           name, r->ghost_e, r->first_e, r->st.last_e_star, r->st.last_plan_time_s, r->verdict,
           r->e, r->rotor_pct, r->margin_pts, r->sink_fps, r->fwd_kt, r->pitch_deg, r->st.plans,
           r->st.failed, scope ? (meet ? "yes" : "NO") : "out of scope", r->wall_s, r->note);
    fflush(stdout);
}

static scenario *load(const char *path)
{
    scenario *sc = malloc(sizeof *sc);
    file_error fe;
    if (sc && scenario_load(path, sc, &fe) == 0) return sc;
    fprintf(stderr, "%s: %s\n", path, sc ? fe.message : "out of memory");
    free(sc);
    return NULL;
}

int main(int argc, char **argv)
{
    bool open_loop = false, grid = false;
    int first = 1, n_level = 0;
    double level_kt[64], level_ft[64];
    for (; first < argc && argv[first][0] == '-'; first++) {
        if (!strcmp(argv[first], "--open-loop"))
            open_loop = true;
        else if (!strcmp(argv[first], "--grid"))
            grid = true;
        else if (!strcmp(argv[first], "--level") && first + 1 < argc && n_level < 64 &&
                 sscanf(argv[first + 1], "%lf:%lf", &level_kt[n_level], &level_ft[n_level]) == 2 &&
                 level_kt[n_level] >= 0.0 && level_kt[n_level] <= 150.0 &&
                 level_ft[n_level] >= 10.0 && level_ft[n_level] <= 5000.0) {
            n_level++;
            first++;
        } else {
            fprintf(stderr, "usage: bench_optimal_pilot [--open-loop] [--grid] [--level KT:FT]... "
                            "[SCENARIO...]\n"
                            "(run from the source tree's root: scenarios/*.json by default)\n");
            return 2;
        }
    }
    ocp_tune_process_allocator();
    if (world_system_init()) {
        fprintf(stderr, "cannot initialise ODE\n");
        return 1;
    }
    glob_t g = {0};
    char **paths = argv + first;
    size_t n_paths = (size_t)(argc - first);
    if (n_paths == 0 && !grid && n_level == 0) {
        if (glob("scenarios/*.json", 0, NULL, &g) != 0) {
            fprintf(stderr, "no scenarios/*.json here: run from the source tree's root\n");
            world_system_close();
            return 2;
        }
        paths = g.gl_pathv;
        n_paths = g.gl_pathc;
    }
    printf("optimal pilot: %s; criterion: safe, rotor >= touchdown minimum + %.0f points, "
           "wherever the first plan's E* <= 1\n\n",
           open_loop ? "open loop on the ghost (--open-loop)" : "live (re-planning, deterministic)",
           MARGIN_POINTS);
    printf("| failure | ghost E | first plan E* | last plan E* | verdict | E | rotor %% | above "
           "min (pts) | "
           "sink ft/s | fwd kt | pitch deg | plans/failed | meets | wall s | note |\n");
    printf("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- "
           "| --- |\n");
    tally t = {0};
    const double t0 = clock_monotonic_s();
    for (size_t i = 0; i < n_paths; i++) {
        scenario *sc = load(paths[i]);
        if (!sc) continue;
        row r;
        fly(sc, open_loop, &r);
        print_row(paths[i], &r, open_loop, &t);
        free(sc);
    }
    if (grid) {
        static const double speeds_kt[] = {0, 20, 40, 60, 80, 100};
        static const double heights_ft[] = {50, 100, 200, 400, 700, 1000};
        for (size_t a = 0; a < sizeof heights_ft / sizeof *heights_ft; a++)
            for (size_t b = 0; b < sizeof speeds_kt / sizeof *speeds_kt && n_level < 64; b++) {
                level_kt[n_level] = speeds_kt[b];
                level_ft[n_level++] = heights_ft[a];
            }
    }
    if (n_level) {
        scenario *base = load("scenarios/default.json");
        for (int k = 0; base && k < n_level; k++) {
            scenario *sc = malloc(sizeof *sc);
            if (!sc) break;
            *sc = *base;
            sc->initial_height_m = level_ft[k] * UNITS_M_PER_FT;
            sc->initial_speed_mps = level_kt[k] * UNITS_MPS_PER_KT;
            sc->initial_flight_path_rad = 0.0;
            sc->failure_kind = SCENARIO_FAILURE_AT_TIME;
            sc->failure_time_s = 1.0;
            char name[64];
            snprintf(name, sizeof name, "level %.0f kt at %.0f ft", level_kt[k], level_ft[k]);
            row r;
            fly(sc, open_loop, &r);
            print_row(name, &r, open_loop, &t);
            free(sc);
        }
        free(base);
    }
    printf("\n%d flights; %d in scope (first plan E* <= 1), %d of them safe with the rotor "
           ">= %.0f points above the touchdown minimum (%.0f s in all)\n",
           t.flights, t.in_scope, t.meet, MARGIN_POINTS, clock_monotonic_s() - t0);
    if (g.gl_pathc) globfree(&g);
    world_system_close();
    return 0;
}
