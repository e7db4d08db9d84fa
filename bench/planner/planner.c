/* bench/planner: the live ghost's planner over real-time flights (issue 12's budgets, and the
 * gauge's hard flights of issue 22).
 *
 * Flights: the flight-test pilot's of scenarios/default.json and scenarios/hover-600ft.json;
 * and the hard ones, where the gauge must keep up as the safe landing is lost: the dive into
 * the ground (tests/scenarios/dive-400ft.json, the keyboard dive of tests/fly as a schedule),
 * the late flare (tests/scenarios/late-collective.json), the flight-test pilot 1.5 and 3 s late
 * from the default scenario, and the lever held (the hold pilot) from each shipped scenario.
 * Each is flown three ways:
 * - async, in real time (the session's 1 ms steps paced by the wall clock, as the window's loop
 *   does): the state at every 0.1 s of flight after the failure goes to an async planner,
 *   refreshed at every step while the solver has not yet taken it (planner_offer,
 *   sim/optimal/planner.h), as the window's live ghost does (app/view/live_ghost.h;
 *   `--every-step`: every step's state, the newest winning), and its latest plan is taken at 60
 *   frames a second;
 * - emulated: the same chain with the solver's time emulated (PLANNER_EMULATED: each solve takes
 *   a fixed time an iteration, the quiet development machine's or `--ms-per-iteration`'s), as
 *   fast as it goes: what the window's gauge would show on a processor of that speed, whatever
 *   the shared machine's load (the same figures on every run);
 * - deterministic: re-plans every 0.1 s, no clock in them: iterations a plan.
 * Printed per flight and in all: plan latency (async: the solver's wall time per plan, the state
 * it solves posted less than a millisecond before it began; emulated: the emulated time) p50
 * and p99, processor time per plan p50 and p99 and, over the long plans, per iteration (what
 * the emulated speed stands for), the gauge's age (flight time now minus the shown plan's
 * state's time) p50 and p99 over the frames with a plan, the gauge's unknown time (frames after
 * the first plan whose gauge says "unknown", as app/view/flight_view.c's gauge rules have it: a
 * stale plan, a failed or bad re-plan; the last second's kept plan is not unknown), iterations
 * per plan, and the plans that failed, were too short, or said "no safe landing" without a
 * solve (the height-rate bound). The floor, measured in the same run: one warm re-plan of a
 * fixed nearby state (the default failure's state 1 kt faster, from the plan of the state
 * itself), the median of ten; latency is printed as a ratio to it. Budgets (docs/performance.md):
 * latency p50 <= 50 ms and p99 <= 150 ms, gauge age <= 0.3 s at p99, unknown time <= 0.3 s in
 * any flight, on the 2-core development machine; the async figures are wall-clock ones, so run
 * it on a quiet machine, or read the emulated ones. The plans are on the live ghost's 60
 * intervals (app/view/live_ghost.h); `bench_planner 100` plans on the optimal pilot's 100 (E*
 * within 1 % of each other, each iteration about 40 % dearer). `--flights default,dive,...` and
 * `--modes async,emulated,deterministic`: only those (the names printed). The solver thread runs
 * at the planner's default nice value (10), as in the window. BENCH_PLANNER_TRACE=1 in the
 * environment prints the frames whose plan is over 0.2 s old or unknown and the plans of 20
 * iterations or more (their messages: which attempts did not converge); =2 every plan.
 */
#define _POSIX_C_SOURCE 200809L /* nanosleep */
#include <fnmatch.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sim/base/series.h"
#include "input/pilots.h"
#include "sim/base/clock.h"
#include "sim/model/trim.h"
#include "sim/model/units.h"
#include "sim/optimal/planner.h"
#include "sim/world/session.h"

static void sleep_until(double t)
{
    const double d = t - clock_monotonic_s();
    if (d <= 0.0) return;
    const struct timespec ts = {.tv_sec = (time_t)d, .tv_nsec = (long)(fmod(d, 1.0) * 1e9)};
    nanosleep(&ts, NULL);
}

typedef struct figures {
    series latency_s, cpu_s, age_s, iterations, det_its;
    int plans, failed, too_short, lost, kept, given_up, stale_frames, unknown_frames, frames,
        det_plans, det_iterations, det_failed;
    double first_s;       /* the first (cold) solve's time, when a frame saw it (plan 1) */
    double long_cpu_s;    /* the processor time of the plans of LONG_PLAN iterations or more */
    long long_iterations; /* and their iterations */
} figures;

/* A long plan: the solves that make the gauge's unknown time; their processor time per
 * iteration is what the emulated solver's speed stands for. */
#define LONG_PLAN 20

/* A flight of the bench: its scenario and pilot. */
typedef struct bench_flight {
    char name[64];
    const char *path;
    enum { PILOT_FLIGHT_TEST, PILOT_HOLD, PILOT_SCHEDULE } pilot;
    double pilot_delay_s; /* > 0: instead of the scenario's */
} bench_flight;

/* The shipped scenarios (each flown by the flight-test pilot on time, 1.5 and 3 s late, and
 * with the lever held), then the built hard flights. */
static const char *const shipped[] = {
    "default",         "climb-60kt",      "hover-30ft",           "hover-100ft",
    "hover-300ft",     "hover-600ft",     "level-40kt-100ft",     "level-60kt-500ft",
    "r22/default",     "r22/climb-60kt",  "r22/hover-30ft",       "r22/hover-100ft",
    "r22/hover-300ft", "r22/hover-600ft", "r22/level-40kt-100ft", "r22/level-60kt-500ft",
};
#define N_SHIPPED ((int)(sizeof shipped / sizeof shipped[0]))
#define N_FLIGHTS (4 * N_SHIPPED + 2)

static char shipped_path[N_SHIPPED][64];

/* Every flight, named SCENARIO/PILOT ("default/ft", "r22/hover-100ft/hold", "dive"). */
static int make_flights(bench_flight *fl)
{
    static const struct {
        const char *suffix;
        int pilot;
        double delay_s;
    } ways[4] = {{"ft", PILOT_FLIGHT_TEST, 0.0},
                 {"ft-late1.5", PILOT_FLIGHT_TEST, 1.5},
                 {"ft-late3", PILOT_FLIGHT_TEST, 3.0},
                 {"hold", PILOT_HOLD, 0.0}};
    int n = 0;
    for (int i = 0; i < N_SHIPPED; i++) {
        snprintf(shipped_path[i], sizeof shipped_path[i], "scenarios/%s.json", shipped[i]);
        for (int w = 0; w < 4; w++, n++) {
            snprintf(fl[n].name, sizeof fl[n].name, "%s/%s", shipped[i], ways[w].suffix);
            fl[n].path = shipped_path[i];
            fl[n].pilot = ways[w].pilot;
            fl[n].pilot_delay_s = ways[w].delay_s;
        }
    }
    fl[n++] = (bench_flight){"dive", "tests/scenarios/dive-400ft.json", PILOT_SCHEDULE, 0.0};
    fl[n++] = (bench_flight){"late", "tests/scenarios/late-collective.json", PILOT_SCHEDULE, 0.0};
    return n;
}

static bench_flight flights[N_FLIGHTS];

/* Whether the gauge shows "unknown" for a plan (app/view/flight_view.c's
 * flight_view_gauge_from_plan, which bench/ cannot link): none yet, a failed or bad re-plan, or
 * a stale plan but the last second's kept one. */
static bool gauge_unknown(const planner_plan *pp)
{
    if (!pp->seq || !pp->has_trajectory) return true;
    if (pp->status == REPLAN_FAILED || pp->status == REPLAN_BAD_STATE) return true;
    return pp->status != REPLAN_TOO_SHORT && pp->stale;
}

static int load(const char *path, scenario *sc)
{
    file_error fe;
    if (scenario_load(path, sc, &fe) == 0) return 0;
    fprintf(stderr, "%s: %s\n", path, fe.message);
    return -1;
}

/* How a flight feeds its planner: ASYNC paced by the wall clock; EMULATED and DETERMINISTIC as
 * fast as they go (the frames then on flight time). */
typedef enum run_mode { RUN_ASYNC, RUN_EMULATED, RUN_DETERMINISTIC } run_mode;
static const char *const mode_names[] = {"async", "emulated", "deterministic"};

/* One flight of sc by fl's pilot, its planner p made for mode. */
static int flight(const scenario *sc, const bench_flight *fl, planner *p, run_mode mode,
                  bool every_step, figures *f)
{
    const bool realtime = mode != RUN_DETERMINISTIC; /* the window's posts and frames */
    const char *name = fl->name;
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    pilot pl;
    char msg[256];
    const int prc = fl->pilot == PILOT_HOLD ? pilot_hold_create(&pl, msg, sizeof msg)
                    : fl->pilot == PILOT_SCHEDULE
                        ? pilot_schedule_create(&pl, &sc->schedule, msg, sizeof msg)
                        : pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, sizeof msg);
    if (prc) {
        fprintf(stderr, "%s\n", msg);
        return -1;
    }
    session_def sd;
    session_def_default(&sd);
    sd.sc = sc;
    sd.pilot = &pl;
    sd.telemetry_every = 0;
    session *s = session_create(&sd, msg, sizeof msg);
    if (!s) {
        fprintf(stderr, "%s\n", msg);
        pilot_destroy(&pl);
        return -1;
    }
    const double step = 1e-3, frame = 1.0 / 60.0, t0 = clock_monotonic_s();
    double next_frame = 0.0;
    long steps = 0;
    uint64_t seen = 0, det_seen = 0;
    session_status st = SESSION_RUNNING;
    while (st == SESSION_RUNNING) {
        st = session_step(s);
        steps++;
        const world_snapshot *sn = session_snapshot(s);
        replan_state rs;
        /* After the failure, before the touchdown (as the live ghost posts). */
        const bool failed = session_get_summary(s)->touchdown.verdict == TOUCHDOWN_NONE &&
                            replan_state_from_snapshot(sn, sc->pilot_delay_s, &rs) == 0;
        if (failed) {
            if (realtime) {
                if (every_step)
                    planner_post(p, &rs);
                else
                    planner_offer(p, &rs); /* as the live ghost does */
            } else {
                const planner_def *d = planner_get_def(p);
                if (planner_post(p, &rs)) {
                    const planner_plan *pp =
                        planner_latest(p, rs.time_since_failure_s + d->latency_s);
                    if (pp->seq != det_seen) {
                        det_seen = pp->seq;
                        f->det_plans++;
                        f->det_iterations += pp->iterations;
                        f->det_failed +=
                            pp->status == REPLAN_FAILED || pp->status == REPLAN_BAD_STATE;
                        if (pp->status != REPLAN_TOO_SHORT)
                            series_push(&f->det_its, pp->iterations);
                    }
                }
            }
        }
        if (!realtime) continue;
        if (failed && sn->t_s >= next_frame) {
            next_frame = sn->t_s + frame;
            const planner_plan *pp = planner_latest(p, rs.time_since_failure_s);
            if (pp->seq && pp->seq != seen) {
                seen = pp->seq;
                /* Solves only: a too-short state publishes at once, without one. */
                if (pp->status != REPLAN_TOO_SHORT) {
                    f->plans++;
                    const double latency =
                        mode == RUN_EMULATED
                            ? fmax(1e-3,
                                   pp->iterations * planner_get_def(p)->emulated_s_per_iteration)
                            : pp->solve_time_s;
                    series_push(&f->latency_s, latency);
                    series_push(&f->cpu_s, pp->solve_cpu_s);
                    if (pp->iterations >= LONG_PLAN) {
                        f->long_cpu_s += pp->solve_cpu_s;
                        f->long_iterations += pp->iterations;
                    }
                    series_push(&f->iterations, pp->iterations);
                    /* Plan 1 is the cold one; a warm re-plan a few ms later can replace it
                     * before the next frame, and the frame then sees plan 2 first. */
                    if (!f->first_s && pp->seq == 1) f->first_s = latency;
                }
                f->failed += pp->status == REPLAN_FAILED || pp->status == REPLAN_BAD_STATE;
                f->too_short += pp->status == REPLAN_TOO_SHORT;
                f->lost += pp->status == REPLAN_LOST;
                f->kept += pp->status == REPLAN_KEPT;
                f->given_up += pp->given_up;
                if (getenv("BENCH_PLANNER_TRACE") &&
                    (pp->iterations >= LONG_PLAN || getenv("BENCH_PLANNER_TRACE")[0] == '2'))
                    fprintf(stderr, "t %.3f plan of %.3f: %s %s\n", rs.time_since_failure_s,
                            pp->solved_time_s, replan_status_name(pp->status), pp->message);
            }
            if (getenv("BENCH_PLANNER_TRACE") && (pp->age_s > 0.2 || gauge_unknown(pp)))
                fprintf(stderr, "t %.3f age %.3f it %d status %s E* %.3f%s\n",
                        rs.time_since_failure_s, pp->age_s, pp->iterations,
                        replan_status_name(pp->status), pp->e_star,
                        gauge_unknown(pp) ? " unknown" : "");
            if (pp->has_trajectory && pp->status != REPLAN_TOO_SHORT)
                series_push(&f->age_s, pp->age_s);
            f->frames++;
            f->stale_frames += pp->stale;
            if (pp->seq) f->unknown_frames += gauge_unknown(pp); /* from the first plan on */
        }
        if (mode == RUN_ASYNC) sleep_until(t0 + steps * step); /* real time */
    }
    printf("%s (%s): touchdown %s, %ld steps, %.1f s of wall time\n", name, mode_names[mode],
           touchdown_verdict_name(session_get_summary(s)->touchdown.verdict), steps,
           clock_monotonic_s() - t0);
    session_destroy(s);
    pilot_destroy(&pl);
    return 0;
}

/* The floor: warm re-plans of the default failure's state 1 kt faster, each from the plan of
 * the state itself (solved again between them), the median of ten solve times. */
static double floor_replan_s(const scenario *sc, int intervals)
{
    replan_def d;
    planner_def pd;
    planner_def_from_scenario(&pd, sc);
    d = pd.replan;
    d.ocp.intervals = intervals;
    replan_def_gauge(&d); /* the live ghost's, as in the window */
    char err[256];
    replan *r = replan_create(&d, err, sizeof err);
    if (!r) {
        fprintf(stderr, "%s\n", err);
        return NAN;
    }
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    trim_request rq = {.speed_mps = sc->initial_speed_mps,
                       .flight_path_rad = sc->initial_flight_path_rad};
    trim_result tr;
    if (trim_solve(&m, &rq, &tr, err, sizeof err) != TRIM_OK) return NAN;
    const replan_state s0 = {.height_m = sc->initial_height_m,
                             .u_mps = tr.x[MODEL_U],
                             .w_mps = tr.x[MODEL_W],
                             .pitch_rad = tr.x[MODEL_PITCH],
                             .omega_rad_s = tr.x[MODEL_OMEGA],
                             .collective_rad = tr.c[MODEL_COLLECTIVE],
                             .cyclic_rad = tr.c[MODEL_CYCLIC]};
    replan_state s1 = s0;
    s1.u_mps += UNITS_MPS_PER_KT;
    series t = {0};
    replan_result res;
    int it = 0;
    for (int k = 0; k < 11; k++) {
        replan_solve(r, &s0, &res);
        replan_result_free(&res);
        replan_solve(r, &s1, &res);
        if (k > 0) series_push(&t, res.solve_time_s), it += res.iterations; /* the first warms up */
        replan_result_free(&res);
    }
    const double med = series_quantile(&t, 0.5);
    printf("floor: a warm re-plan 1 kt off, %.1f iterations, median %.1f ms of 10\n", it / 10.0,
           1e3 * med);
    free(t.v);
    replan_destroy(r);
    return med;
}

static void report(const char *name, figures *f, double floor_s)
{
    if (!f->frames && !f->det_plans) return; /* not flown (--modes) */
    const double l50 = series_quantile(&f->latency_s, 0.5),
                 l99 = series_quantile(&f->latency_s, 0.99);
    printf("%s_plans: %d (failed %d, no safe landing without a solve %d, the last verdict kept "
           "%d), %d too short, given up for a newer state with none %d\n",
           name, f->plans, f->failed, f->lost, f->kept, f->too_short, f->given_up);
    printf("%s_unknown_s: %.3f (%d frames at 60 Hz)\n", name, f->unknown_frames / 60.0,
           f->unknown_frames);
    if (f->first_s > 0.0)
        printf("%s_first_plan_ms: %.0f (cold)\n", name, 1e3 * f->first_s);
    else if (f->plans && strncmp(name, "all", 3) != 0) /* "all" pools the flights' series only */
        printf("%s_first_plan_ms: not seen (the next plan replaced it within a frame)\n", name);
    printf("%s_latency_p50_ms: %.1f (%.2f x floor)\n%s_latency_p99_ms: %.1f (%.2f x floor)\n", name,
           1e3 * l50, l50 / floor_s, name, 1e3 * l99, l99 / floor_s);
    printf("%s_solve_cpu_p50_ms: %.1f\n%s_solve_cpu_p99_ms: %.1f\n", name,
           1e3 * series_quantile(&f->cpu_s, 0.5), name, 1e3 * series_quantile(&f->cpu_s, 0.99));
    if (f->long_iterations)
        printf("%s_long_plan_cpu_per_iteration_ms: %.2f (plans of %d iterations or more)\n", name,
               1e3 * f->long_cpu_s / f->long_iterations, LONG_PLAN);
    printf("%s_age_p50_s: %.3f\n%s_age_p99_s: %.3f\n", name, series_quantile(&f->age_s, 0.5), name,
           series_quantile(&f->age_s, 0.99));
    printf("%s_iterations_p50: %.0f\n%s_iterations_p99: %.0f\n", name,
           series_quantile(&f->iterations, 0.5), name, series_quantile(&f->iterations, 0.99));
    printf("%s_stale_frames: %d of %d\n", name, f->stale_frames, f->frames);
    if (f->det_plans)
        printf("%s_deterministic_plans: %d (failed %d), %.2f iterations a plan, p99 %.0f, max "
               "%.0f\n",
               name, f->det_plans, f->det_failed, (double)f->det_iterations / f->det_plans,
               series_quantile(&f->det_its, 0.99), series_quantile(&f->det_its, 1.0));
}

static void figures_free(figures *f)
{
    free(f->latency_s.v);
    free(f->cpu_s.v);
    free(f->age_s.v);
    free(f->iterations.v);
    free(f->det_its.v);
}

/* A flight's figures into all's ("all" pools the series and counts, not first_s). */
static void pool(figures *all, const figures *f)
{
    series_append(&all->latency_s, &f->latency_s);
    series_append(&all->cpu_s, &f->cpu_s);
    series_append(&all->age_s, &f->age_s);
    series_append(&all->iterations, &f->iterations);
    series_append(&all->det_its, &f->det_its);
    all->plans += f->plans;
    all->failed += f->failed;
    all->too_short += f->too_short;
    all->lost += f->lost;
    all->kept += f->kept;
    all->given_up += f->given_up;
    all->stale_frames += f->stale_frames;
    all->unknown_frames += f->unknown_frames;
    all->frames += f->frames;
    all->det_plans += f->det_plans;
    all->det_iterations += f->det_iterations;
    all->det_failed += f->det_failed;
    all->long_cpu_s += f->long_cpu_s;
    all->long_iterations += f->long_iterations;
}

/* The worst flight's unknown time so far. */
static void worst(const figures *f, const char *name, double *worst_s, const char **worst_name)
{
    if (f->unknown_frames / 60.0 > *worst_s) {
        *worst_s = f->unknown_frames / 60.0;
        *worst_name = name;
    }
}

/* Whether name matches a pattern of the comma-separated list (fnmatch's: "r22*,*hold,dive"; NULL:
 * every name). */
static bool chosen(const char *list, const char *name)
{
    if (!list) return true;
    char pat[128];
    for (const char *c = list; *c;) {
        const size_t n = strcspn(c, ",");
        if (n < sizeof pat) {
            memcpy(pat, c, n);
            pat[n] = '\0';
            if (fnmatch(pat, name, 0) == 0) return true;
        }
        c += n + (c[n] == ',');
    }
    return false;
}

int main(int argc, char **argv)
{
    /* bench_planner [INTERVALS] [--every-step] [--flights A,B,...]: the plans' mesh (default 60,
     * the live ghost's). */
    int intervals = 60;
    bool every_step = false;
    const char *only = NULL, *modes_only = NULL;
    double ms_per_iteration = 0.0; /* the emulated solver's; 0: planner_def_default's */
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--every-step"))
            every_step = true;
        else if (!strcmp(argv[i], "--flights") && i + 1 < argc)
            only = argv[++i];
        else if (!strcmp(argv[i], "--modes") && i + 1 < argc)
            modes_only = argv[++i];
        else if (!strcmp(argv[i], "--ms-per-iteration") && i + 1 < argc)
            ms_per_iteration = atof(argv[++i]);
        else
            intervals = atoi(argv[i]);
    }
    if (intervals < 10 || intervals > 400 || ms_per_iteration < 0.0 || ms_per_iteration > 1e3) {
        fprintf(stderr,
                "usage: bench_planner [intervals, 10 to 400] [--every-step] [--flights "
                "NAME,...] [--modes async,emulated,deterministic] [--ms-per-iteration MS]\n");
        return 2;
    }
    ocp_tune_process_allocator(); /* as the autorot executable does */
    world_system_init();
    const int n_flights = make_flights(flights);
    static scenario sc[N_FLIGHTS];
    for (int i = 0; i < n_flights; i++) {
        if (!chosen(only, flights[i].name)) continue;
        if (load(flights[i].path, &sc[i])) return 1;
        if (flights[i].pilot_delay_s > 0.0) sc[i].pilot_delay_s = flights[i].pilot_delay_s;
    }
    printf("plans on %d intervals, states posted %s\n", intervals,
           every_step ? "every step" : "every 0.1 s of flight (the window's live ghost)");
    static scenario floor_sc;
    if (load("scenarios/default.json", &floor_sc)) return 1;
    const double floor_s = floor_replan_s(&floor_sc, intervals);
    /* The emulated solver's speed: the quiet development machine's (planner_def_default's), or
     * --ms-per-iteration's; set it against the long plans' processor time per iteration. */
    planner_def dd;
    planner_def_default(&dd);
    const double s_per_iteration =
        ms_per_iteration > 0.0 ? 1e-3 * ms_per_iteration : dd.emulated_s_per_iteration;
    printf("emulated solver: %.2f ms an iteration%s\n", 1e3 * s_per_iteration,
           ms_per_iteration > 0.0 ? "" : " (the quiet development machine's)");
    figures all = {0}, all_emu = {0}, each[N_FLIGHTS], emu[N_FLIGHTS];
    memset(each, 0, sizeof each);
    memset(emu, 0, sizeof emu);
    double unknown_worst = 0.0, unknown_worst_emu = 0.0;
    const char *unknown_worst_name = "none", *unknown_worst_emu_name = "none";
    for (int i = 0; i < n_flights; i++) {
        if (!chosen(only, flights[i].name)) continue;
        for (int mode = RUN_ASYNC; mode <= RUN_DETERMINISTIC; mode++) {
            if (!chosen(modes_only, mode_names[mode])) continue;
            planner_def d;
            planner_def_from_scenario(&d, &sc[i]);
            d.replan.ocp.intervals = intervals;
            replan_def_gauge(&d.replan); /* the live ghost's, as in the window */
            d.emulated_s_per_iteration = s_per_iteration;
            d.mode = mode == RUN_ASYNC      ? PLANNER_ASYNC
                     : mode == RUN_EMULATED ? PLANNER_EMULATED
                                            : PLANNER_DETERMINISTIC;
            char err[256];
            planner *p = planner_create(&d, err, sizeof err);
            if (!p) {
                fprintf(stderr, "%s\n", err);
                return 1;
            }
            if (flight(&sc[i], &flights[i], p, (run_mode)mode, every_step,
                       mode == RUN_EMULATED ? &emu[i] : &each[i]))
                return 1;
            planner_destroy(p);
        }
        report(flights[i].name, &each[i], floor_s);
        char ename[96];
        snprintf(ename, sizeof ename, "%.63s_emulated", flights[i].name);
        report(ename, &emu[i], floor_s);
        worst(&each[i], flights[i].name, &unknown_worst, &unknown_worst_name);
        worst(&emu[i], flights[i].name, &unknown_worst_emu, &unknown_worst_emu_name);
        pool(&all, &each[i]);
        pool(&all_emu, &emu[i]);
    }
    report("all", &all, floor_s);
    report("all_emulated", &all_emu, floor_s);
    if (chosen(modes_only, "async"))
        printf("unknown_worst_flight_s: %.3f (%s)\n", unknown_worst, unknown_worst_name);
    if (chosen(modes_only, "emulated"))
        printf("unknown_worst_flight_emulated_s: %.3f (%s)\n", unknown_worst_emu,
               unknown_worst_emu_name);
    printf("budget_latency_p50_ms: 50\nbudget_latency_p99_ms: 150\nbudget_age_p99_s: 0.3\n"
           "budget_unknown_s: 0.3 (in any flight)\n");
    for (int i = 0; i < n_flights; i++) figures_free(&each[i]), figures_free(&emu[i]);
    figures_free(&all);
    figures_free(&all_emu);
    world_system_close();
    return 0;
}
