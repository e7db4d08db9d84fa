/* bench/planner: the live ghost's planner over real-time flights (issue 12's budgets).
 *
 * The flight-test pilot flies scenarios/default.json and scenarios/hover-600ft.json in real
 * time (the session's 1 ms steps paced by the wall clock, as the window's loop does), posting
 * the state at every 0.1 s of flight after the failure to an async planner, refreshed at every
 * step while the solver has not yet taken it (planner_offer, sim/optimal/planner.h), as the
 * window's live ghost does (app/view/live_ghost.h; `--every-step`: every step's state, the
 * newest winning), and taking its
 * latest plan at 60 frames a second. Printed per flight and in all: plan latency (the solver's
 * wall time per plan; the state it solves was posted less than a millisecond before it began)
 * p50 and p99, the gauge's age (flight time now minus the shown plan's state's time) p50 and
 * p99 over the frames with a plan, iterations per plan, and the plans that failed, were too
 * short or stale. The floor, measured in the same run: one warm re-plan of a fixed nearby state
 * (the default failure's state 1 kt faster, from the plan of the state itself), the median of
 * ten; latency is printed as a ratio to it. Then the deterministic mode's iterations over the
 * same flights (re-plans every 0.1 s, no wall clock in them). Budgets (DESIGN.md): latency p50
 * <= 50 ms and p99 <= 150 ms, gauge age <= 0.3 s at p99, on the 2-core development machine;
 * run it on a quiet machine (wall-clock figures). The plans are on the live ghost's 60
 * intervals (app/view/live_ghost.h); `bench_planner 100` plans on the optimal pilot's 100 (E*
 * within 1 % of each other, each iteration about 40 % dearer). The solver thread runs at the
 * planner's default nice value (10), as in the window; on a quiet machine it makes no
 * difference here.
 */
#define _POSIX_C_SOURCE 200809L /* nanosleep */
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
    series latency_s, cpu_s, age_s, iterations;
    int plans, failed, too_short, stale_frames, frames, det_plans, det_iterations;
    double first_s; /* the first (cold) solve's time, when a frame saw it (plan 1) */
} figures;

static int load(const char *path, scenario *sc)
{
    file_error fe;
    if (scenario_load(path, sc, &fe) == 0) return 0;
    fprintf(stderr, "%s: %s\n", path, fe.message);
    return -1;
}

/* One flight of sc by the flight-test pilot; with p (async) paced by the wall clock, else fed
 * to a deterministic planner as fast as it goes. */
static int flight(const scenario *sc, planner *p, bool realtime, bool every_step, figures *f,
                  const char *name)
{
    model m;
    model_init(&m, &sc->heli, sc->air_density_kg_m3, NULL);
    pilot pl;
    char msg[256];
    if (pilot_flight_test_create(&pl, &sc->flight_test, &m, msg, sizeof msg)) {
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
    uint64_t seen = 0;
    session_status st = SESSION_RUNNING;
    while (st == SESSION_RUNNING) {
        st = session_step(s);
        steps++;
        const world_snapshot *sn = session_snapshot(s);
        replan_state rs;
        const bool failed = replan_state_from_snapshot(sn, sc->pilot_delay_s, &rs) == 0;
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
                    f->det_plans++;
                    f->det_iterations += pp->iterations;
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
                    series_push(&f->latency_s, pp->solve_time_s);
                    series_push(&f->cpu_s, pp->solve_cpu_s);
                    series_push(&f->iterations, pp->iterations);
                    /* Plan 1 is the cold one; a warm re-plan a few ms later can replace it
                     * before the next frame, and the frame then sees plan 2 first. */
                    if (!f->first_s && pp->seq == 1) f->first_s = pp->solve_time_s;
                }
                f->failed += pp->status == REPLAN_FAILED || pp->status == REPLAN_BAD_STATE;
                f->too_short += pp->status == REPLAN_TOO_SHORT;
            }
            if (getenv("BENCH_PLANNER_TRACE") && pp->age_s > 0.2)
                fprintf(stderr, "t %.3f age %.3f it %d status %s\n", rs.time_since_failure_s,
                        pp->age_s, pp->iterations, replan_status_name(pp->status));
            if (pp->has_trajectory && pp->status != REPLAN_TOO_SHORT)
                series_push(&f->age_s, pp->age_s);
            f->frames++;
            f->stale_frames += pp->stale;
        }
        sleep_until(t0 + steps * step); /* real time */
    }
    printf("%s: touchdown %s, %ld steps, %.1f s of wall time\n", name,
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
    const double l50 = series_quantile(&f->latency_s, 0.5),
                 l99 = series_quantile(&f->latency_s, 0.99);
    printf("%s_plans: %d solved (failed %d), %d too short\n", name, f->plans, f->failed,
           f->too_short);
    if (f->first_s > 0.0)
        printf("%s_first_plan_ms: %.0f (cold)\n", name, 1e3 * f->first_s);
    else if (f->plans && strcmp(name, "all") != 0) /* "all" pools the flights' series only */
        printf("%s_first_plan_ms: not seen (the next plan replaced it within a frame)\n", name);
    printf("%s_latency_p50_ms: %.1f (%.2f x floor)\n%s_latency_p99_ms: %.1f (%.2f x floor)\n", name,
           1e3 * l50, l50 / floor_s, name, 1e3 * l99, l99 / floor_s);
    printf("%s_solve_cpu_p50_ms: %.1f\n%s_solve_cpu_p99_ms: %.1f\n", name,
           1e3 * series_quantile(&f->cpu_s, 0.5), name, 1e3 * series_quantile(&f->cpu_s, 0.99));
    printf("%s_age_p50_s: %.3f\n%s_age_p99_s: %.3f\n", name, series_quantile(&f->age_s, 0.5), name,
           series_quantile(&f->age_s, 0.99));
    printf("%s_iterations_p50: %.0f\n%s_iterations_p99: %.0f\n", name,
           series_quantile(&f->iterations, 0.5), name, series_quantile(&f->iterations, 0.99));
    printf("%s_stale_frames: %d of %d\n", name, f->stale_frames, f->frames);
    if (f->det_plans)
        printf("%s_deterministic_plans: %d, %.2f iterations a plan\n", name, f->det_plans,
               (double)f->det_iterations / f->det_plans);
}

int main(int argc, char **argv)
{
    /* bench_planner [INTERVALS] [--every-step]: the plans' mesh (default 60, the live ghost's). */
    int intervals = 60;
    bool every_step = false;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--every-step"))
            every_step = true;
        else
            intervals = atoi(argv[i]);
    }
    if (intervals < 10 || intervals > 400) {
        fprintf(stderr, "usage: bench_planner [intervals, 10 to 400] [--every-step]\n");
        return 2;
    }
    ocp_tune_process_allocator(); /* as the autorot executable does */
    world_system_init();
    const char *paths[] = {"scenarios/default.json", "scenarios/hover-600ft.json"};
    const char *names[] = {"default", "hover600"};
    static scenario sc[2];
    for (int i = 0; i < 2; i++)
        if (load(paths[i], &sc[i])) return 1;
    printf("plans on %d intervals, states posted %s\n", intervals,
           every_step ? "every step" : "every 0.1 s of flight (the window's live ghost)");
    const double floor_s = floor_replan_s(&sc[0], intervals);
    figures all = {0}, each[2];
    memset(each, 0, sizeof each);
    for (int i = 0; i < 2; i++) {
        for (int mode = 0; mode < 2; mode++) {
            planner_def d;
            planner_def_from_scenario(&d, &sc[i]);
            d.replan.ocp.intervals = intervals;
            replan_def_gauge(&d.replan); /* the live ghost's, as in the window */
            d.mode = mode ? PLANNER_DETERMINISTIC : PLANNER_ASYNC;
            char err[256];
            planner *p = planner_create(&d, err, sizeof err);
            if (!p) {
                fprintf(stderr, "%s\n", err);
                return 1;
            }
            if (flight(&sc[i], p, mode == 0, every_step, &each[i], names[i])) return 1;
            planner_destroy(p);
        }
        report(names[i], &each[i], floor_s);
        series_append(&all.latency_s, &each[i].latency_s);
        series_append(&all.age_s, &each[i].age_s);
        series_append(&all.cpu_s, &each[i].cpu_s);
        series_append(&all.iterations, &each[i].iterations);
        all.plans += each[i].plans;
        all.failed += each[i].failed;
        all.too_short += each[i].too_short;
        all.stale_frames += each[i].stale_frames;
        all.frames += each[i].frames;
        all.det_plans += each[i].det_plans;
        all.det_iterations += each[i].det_iterations;
    }
    report("all", &all, floor_s);
    printf("budget_latency_p50_ms: 50\nbudget_latency_p99_ms: 150\nbudget_age_p99_s: 0.3\n");
    for (int i = 0; i < 2; i++) {
        free(each[i].latency_s.v);
        free(each[i].cpu_s.v);
        free(each[i].age_s.v);
        free(each[i].iterations.v);
    }
    free(all.latency_s.v);
    free(all.cpu_s.v);
    free(all.age_s.v);
    free(all.iterations.v);
    world_system_close();
    return 0;
}
