/* test_planner: the live ghost's planner (sim/optimal/planner.h), built with ThreadSanitizer in
 * scripts/test (the "threads" label): the solver thread publishes the newest state's plans
 * while the owner posts and takes them; failed, bad and old plans are marked stale and keep the
 * last good trajectory; offered states are planned at the re-plan instants, from the newest
 * state offered while the solver was busy; the deterministic mode gives the same plans bit for bit
 * on two runs, and the emulated one shows each plan its iterations later; the solver thread
 * alone runs at the planner's nice value; a lost verdict stays current longer; a long solve gives
 * way to a newer state the height-rate bound finds lost. The landing problems
 * run at 40 intervals (TSan slows the solver about tenfold). */
#define _POSIX_C_SOURCE 200809L /* nanosleep */
#include "testkit.h"

#include "optimal/optimal_testkit.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sys/resource.h>

#include "input/pilots.h"
#include "sim/files/hash.h"
#include "sim/model/units.h"
#include "sim/optimal/planner.h"
#include "sim/optimal/scenario_optimal.h"
#include "sim/world/session.h"

#define INTERVALS 40

static void sleep_ms(double ms)
{
    const struct timespec ts = {.tv_sec = (time_t)(ms / 1000.0),
                                .tv_nsec = (long)(fmod(ms, 1000.0) * 1e6)};
    nanosleep(&ts, NULL);
}

static void planner_setup(planner_def *d, const scenario *sc, planner_mode mode)
{
    planner_def_from_scenario(d, sc);
    d->mode = mode;
    d->replan.ocp.intervals = INTERVALS;
}

static planner *make(const planner_def *d)
{
    char err[256];
    planner *p = planner_create(d, err, sizeof err);
    CHECK_MSG(p != NULL, "%s", err);
    return p;
}

/* The flight-test pilot's states every step after the failure, up to t_end_s. */
typedef struct flight {
    int n;
    replan_state *st;
} flight;

static bool fly(const scenario *sc, double t_end_s, flight *f)
{
    f->n = 0;
    f->st = malloc(sizeof *f->st * (size_t)(t_end_s / 0.001 + 10));
    if (!f->st) return false;
    pilot pl;
    session *s = tk_flight_test_session(sc, &pl, 3.0);
    if (!s) return false;
    while (s && session_step(s) == SESSION_RUNNING) {
        replan_state st;
        if (replan_state_from_snapshot(session_snapshot(s), sc->pilot_delay_s, &st)) continue;
        if (st.time_since_failure_s > t_end_s) break;
        f->st[f->n++] = st;
    }
    session_destroy(s);
    pilot_destroy(&pl);
    return f->n > 0;
}

/* A hash of everything a plan shows but its wall-clock solve time. */
static uint64_t plan_hash(const planner_plan *pl)
{
    uint64_t h = HASH_FNV1A_INIT;
    const double v[] = {(double)pl->seq,   (double)pl->status, (double)pl->has_trajectory,
                        (double)pl->stale, pl->e_star,         pl->state_time_s,
                        pl->age_s,         pl->solved_time_s,  (double)pl->iterations,
                        pl->height_ref_m};
    h = hash_fnv1a(h, v, sizeof v);
    const size_t n = (size_t)pl->traj.n;
    if (n) {
        h = hash_fnv1a(h, pl->traj.t_s, n * sizeof(double));
        h = hash_fnv1a(h, pl->traj.x, n * TRAJ_NX * sizeof(double));
        h = hash_fnv1a(h, pl->traj.u, n * 2 * sizeof(double));
    }
    return h;
}

typedef struct fixture {
    scenario *sc;
    flight fl; /* the default scenario's first 3 s after the failure */
} fixture;

static fixture fx;

/* Waits until the planner shows a plan of the state at time t (the async solver finishing). */
static const planner_plan *wait_for(planner *p, double t, double now)
{
    const planner_plan *pl = planner_latest(p, now);
    for (int k = 0; k < 6000 && pl->solved_time_s != t; k++) {
        sleep_ms(10.0);
        pl = planner_latest(p, now);
    }
    return pl;
}

TEST(async_publishes_the_newest_states_plans)
{
    /* The owner posts the flight's states every 10 ms of flight time, taking the latest plan
     * after each post while the solver thread works; after every fiftieth post it waits for
     * that state's plan (so that some plans come however slowly the solver runs, as under
     * TSan). Every plan shown is of a state already posted, in order; the waited-for state's
     * plan is the one shown (the newest state won the mailbox). */
    planner_def d;
    planner_setup(&d, fx.sc, PLANNER_ASYNC);
    planner *p = make(&d);
    if (!p) return;
    uint64_t last_seq = 0;
    int plans = 0, ok = 0, bad_order = 0, waited = 0, waited_right = 0;
    double last_state_t = -1.0, worst_e = 0.0;
    for (int i = 0; i < fx.fl.n; i += 10) {
        const replan_state *st = &fx.fl.st[i];
        const double t = st->time_since_failure_s;
        planner_post(p, st);
        const planner_plan *pl;
        if (i % 500 == 0) {
            pl = wait_for(p, t, t);
            waited++;
            waited_right += pl->solved_time_s == t;
        } else {
            sleep_ms(1.0);
            pl = planner_latest(p, t);
        }
        if (pl->seq == last_seq) continue;
        plans++;
        if (pl->seq < last_seq || pl->solved_time_s > t + 1e-12 || pl->solved_time_s < last_state_t)
            bad_order++;
        last_seq = pl->seq;
        last_state_t = pl->solved_time_s;
        if (pl->status == REPLAN_OK) {
            ok++;
            worst_e = fmax(worst_e, pl->e_star);
            CHECK(pl->has_trajectory && pl->traj.n > INTERVALS);
            CHECK_NEAR(pl->traj.t_s[0], pl->state_time_s, 1e-9);
        }
    }
    printf("async: %d plans shown while %d states were posted (%d solved), %d of %d waited-for "
           "states' plans shown, the worst E* %.3f\n",
           plans, fx.fl.n / 10, ok, waited_right, waited, worst_e);
    CHECK(waited >= 6 && waited_right == waited);
    CHECK(plans >= waited && ok >= waited);
    CHECK(bad_order == 0);
    CHECK(worst_e < 1.0); /* the default scenario keeps a safe landing all along */
    planner_destroy(p);
}

/* The flight's first state at or after t since the failure. */
static const replan_state *state_at(double t)
{
    for (int i = 0; i < fx.fl.n; i++)
        if (fx.fl.st[i].time_since_failure_s >= t - 1e-9) return &fx.fl.st[i];
    return &fx.fl.st[fx.fl.n - 1];
}

TEST(offered_states_are_planned_at_instants_from_the_newest)
{
    /* The failure's state starts a cold solve. While it runs, the 0.1 s instant's state is
     * posted and the 0.15 s state, offered next, replaces it: the next plan is the 0.15 s
     * state's, and the instant's is never solved (a cold solve outlasts three offers). With the
     * solver idle, a state between instants is not posted at all, and the next instant's is. */
    planner_def d;
    planner_setup(&d, fx.sc, PLANNER_ASYNC);
    planner *p = make(&d);
    if (!p) return;
    const replan_state *s0 = state_at(0.0), *s1 = state_at(0.1), *s15 = state_at(0.15),
                       *s17 = state_at(0.17), *s2 = state_at(0.2);
    planner_offer(p, s0);
    planner_offer(p, s1);
    planner_offer(p, s15);
    const double t15 = s15->time_since_failure_s;
    const planner_plan *pl = wait_for(p, t15, t15);
    CHECK_NEAR(pl->solved_time_s, t15, 1e-12);
    /* The failure's state (unless the 0.1 s one replaced it before the solver woke) and the
     * 0.15 s state's: the 0.1 s state's would make a third. */
    const uint64_t seq = pl->seq;
    CHECK(seq == 1 || seq == 2);
    planner_offer(p, s17);
    sleep_ms(100.0);
    CHECK(planner_latest(p, s17->time_since_failure_s)->seq == seq);
    planner_offer(p, s2);
    const double t2 = s2->time_since_failure_s;
    pl = wait_for(p, t2, t2);
    CHECK_NEAR(pl->solved_time_s, t2, 1e-12);
    CHECK(pl->seq == seq + 1);
    planner_destroy(p);
}

TEST(failed_bad_and_old_plans_are_stale)
{
    const replan_state *s0 = &fx.fl.st[0], *s1 = &fx.fl.st[fx.fl.n / 2];
    /* ASYNC: a state that is not finite is published as a bad state, stale, with the last good
     * trajectory and E* kept. */
    planner_def d;
    planner_setup(&d, fx.sc, PLANNER_ASYNC);
    planner *p = make(&d);
    if (!p) return;
    const planner_plan *none = planner_latest(p, 0.0);
    CHECK(none->seq == 0 && none->stale && !none->has_trajectory);
    planner_post(p, s0);
    const planner_plan *good = wait_for(p, s0->time_since_failure_s, s0->time_since_failure_s);
    CHECK(good->status == REPLAN_OK && !good->stale);
    const double e_good = good->e_star;
    replan_state nan_state = *s1;
    nan_state.u_mps = NAN;
    planner_post(p, &nan_state);
    const planner_plan *bad = wait_for(p, s1->time_since_failure_s, s1->time_since_failure_s);
    CHECK(bad->status == REPLAN_BAD_STATE && bad->stale && bad->has_trajectory);
    CHECK(bad->e_star == e_good && bad->state_time_s == s0->time_since_failure_s);
    CHECK(strstr(bad->message, "finite") != NULL);
    /* A reset forgets everything. */
    planner_reset(p);
    const planner_plan *reset = planner_latest(p, 10.0);
    CHECK(reset->seq == 0 && reset->stale && !reset->has_trajectory);
    planner_destroy(p);
    /* DETERMINISTIC: a failed solve (one iteration allowed, no cold retry) is stale and keeps
     * the good plan; a good plan past max_age_s is stale by its age alone. */
    planner_setup(&d, fx.sc, PLANNER_DETERMINISTIC);
    d.replan.max_iterations_warm = 1;
    d.replan.retry_cold = false;
    p = make(&d);
    if (!p) return;
    CHECK(planner_post(p, s0) == 1);
    const double t0 = s0->time_since_failure_s;
    CHECK(planner_latest(p, t0)->seq == 0); /* not shown before its latency */
    const planner_plan *pl = planner_latest(p, t0 + d.latency_s);
    CHECK(pl->seq == 1 && pl->status == REPLAN_OK && !pl->stale);
    CHECK_NEAR(pl->age_s, d.latency_s, 1e-12);
    const double e0 = pl->e_star;
    pl = planner_latest(p, t0 + d.max_age_s + 0.01);
    CHECK(pl->stale && pl->status == REPLAN_OK); /* old, not failed */
    replan_state off = *s1;
    off.u_mps += 10.0 * UNITS_MPS_PER_KT; /* far from the plan: one iteration cannot do */
    CHECK(planner_post(p, &off) == 1);
    pl = planner_latest(p, off.time_since_failure_s + d.latency_s);
    printf("one iteration from 10 kt off the plan: %s (%s)\n", replan_status_name(pl->status),
           pl->message);
    CHECK(pl->seq == 2 && pl->status == REPLAN_FAILED && pl->stale);
    CHECK(pl->has_trajectory && pl->e_star == e0 && pl->state_time_s == t0);
    CHECK(pl->solved_time_s == off.time_since_failure_s);
    planner_destroy(p);
}

TEST(a_lost_verdict_stays_current_longer)
{
    /* The gauge's planner (replan_def_gauge) from a state that cannot land safely: the dive of
     * tests/scenarios/dive-400ft.json 4.5 s after the failure, 60 m up and sinking at 36 m/s.
     * The height-rate bound answers it (REPLAN_LOST, no solve), a good plan whose E* (> 1) is a
     * lower bound; it stays current past max_age_s until the next plan by default (a safe
     * landing does not come back by itself within the limits: planner.c), and up to
     * max_age_lost_s when that is set. */
    scenario *dive = tk_scenario("tests/scenarios/dive-400ft.json");
    if (!dive) return;
    replan_state st = {0};
    const bool got = tk_state_at(dive, false, 4.5, &st);
    planner_def d;
    planner_setup(&d, dive, PLANNER_DETERMINISTIC);
    replan_def_gauge(&d.replan);
    planner *p = got ? make(&d) : NULL;
    if (!p) {
        free(dive);
        return;
    }
    CHECK(planner_post(p, &st) == 1);
    const double t0 = st.time_since_failure_s;
    const planner_plan *pp = planner_latest(p, t0 + d.latency_s);
    printf("the dive at %.2f s: %s, E* %.2f (%s)\n", t0, replan_status_name(pp->status), pp->e_star,
           pp->message);
    CHECK(pp->seq == 1 && pp->status == REPLAN_LOST && pp->iterations == 0);
    CHECK(pp->has_trajectory && pp->e_star > 1.0 && !pp->stale);
    pp = planner_latest(p, t0 + d.max_age_s + 0.01);
    CHECK(!pp->stale);
    pp = planner_latest(p, t0 + 60.0);
    CHECK(!pp->stale && pp->seq == 1);
    planner_destroy(p);
    d.max_age_lost_s = 3.0;
    p = make(&d);
    if (p) {
        CHECK(planner_post(p, &st) == 1);
        CHECK(!planner_latest(p, t0 + 2.9)->stale);
        CHECK(planner_latest(p, t0 + 3.01)->stale);
        planner_destroy(p);
    }
    free(dive);
}

TEST(a_long_solve_gives_way_to_a_newer_state_with_no_safe_landing)
{
    /* The gauge's planner on the R22's default failure with the lever held: the state 10.16 s
     * after the failure, the landing just lost, is a long cold solve (some 200 iterations); a
     * state 0.14 s later, posted while it runs, is one the height-rate bound certifies has no
     * safe landing. The solver gives up the solve in hand at its next iteration and answers the
     * newer state at once (REPLAN_LOST, no solve): the first plan shown is that one, the solve
     * it gave up counted, and the older state's plan is never shown. */
    scenario *r22 = tk_scenario("scenarios/r22/default.json");
    if (!r22) return;
    replan_state a, b;
    if (!tk_state_at(r22, true, 10.16, &a) || !tk_state_at(r22, true, 10.30, &b)) {
        free(r22);
        return;
    }
    planner_def d;
    planner_setup(&d, r22, PLANNER_ASYNC);
    replan_def_gauge(&d.replan);
    planner *p = make(&d);
    if (!p) {
        free(r22);
        return;
    }
    planner_post(p, &a);
    sleep_ms(300.0); /* the solver has taken a and is on its long solve */
    planner_post(p, &b);
    const planner_plan *pl = wait_for(p, b.time_since_failure_s, b.time_since_failure_s);
    printf("the R22 held: first plan of %.3f s: %s, E* %.2f, %d given up (%s)\n", pl->solved_time_s,
           replan_status_name(pl->status), pl->e_star, pl->given_up, pl->message);
    CHECK(pl->seq == 1 && pl->solved_time_s == b.time_since_failure_s);
    CHECK(pl->status == REPLAN_LOST && pl->iterations == 0 && pl->e_star > 1.0);
    CHECK(pl->given_up == 1 && !pl->stale);
    planner_destroy(p);
    free(r22);
}

TEST(emulated_shows_plans_their_iterations_later)
{
    /* The benches' emulated solver (PLANNER_EMULATED): the states of the default flight's first
     * 3 s offered at every step, as the live ghost offers them, and the latest plan taken at
     * every step. A solve takes the newest state offered once the emulated solver is free (the
     * ASYNC mailbox on flight time): each plan is of a state offered no earlier than the end
     * of the solve before it, and first shown emulated_s_per_iteration per iteration (at least
     * 1 ms) after it, within a step; no clock is in it, so that two runs show the same plans. */
    uint64_t hash[2] = {0, 0};
    for (int run = 0; run < 2; run++) {
        planner_def d;
        planner_setup(&d, fx.sc, PLANNER_EMULATED);
        d.emulated_s_per_iteration = 0.01;
        planner *p = make(&d);
        if (!p) return;
        const double step = fx.fl.st[1].time_since_failure_s - fx.fl.st[0].time_since_failure_s;
        uint64_t seq = 0, h = HASH_FNV1A_INIT;
        double free_at = -1.0;
        int shown = 0, late = 0, early = 0;
        for (int i = 0; i < fx.fl.n; i++) {
            const replan_state *st = &fx.fl.st[i];
            planner_offer(p, st);
            const double now = st->time_since_failure_s;
            const planner_plan *pl = planner_latest(p, now);
            if (pl->seq == seq) continue;
            seq = pl->seq;
            shown++;
            const double cost = fmax(1e-3, pl->iterations * d.emulated_s_per_iteration);
            const double due = pl->solved_time_s + cost;
            late += now > due + step + 1e-9;
            early += now < due - 1e-9 || pl->solved_time_s < free_at - 1e-9;
            free_at = due;
            const uint64_t ph = plan_hash(pl);
            h = hash_fnv1a(h, &ph, sizeof ph);
        }
        printf("emulated run %d: %d plans shown, %d late, %d early\n", run, shown, late, early);
        CHECK(shown > 15 && late == 0 && early == 0);
        hash[run] = h;
        planner_destroy(p);
    }
    CHECK(hash[0] == hash[1]);
}

/* One deterministic run over the fixture's flight: a plan query every 1/30 s of flight time,
 * every state posted; the hash of every plan shown. */
static uint64_t deterministic_run(int *shown, int *solved)
{
    planner_def d;
    planner_setup(&d, fx.sc, PLANNER_DETERMINISTIC);
    planner *p = make(&d);
    if (!p) return 0;
    uint64_t h = HASH_FNV1A_INIT;
    double next_frame = 0.0;
    *shown = *solved = 0;
    uint64_t seq = 0;
    for (int i = 0; i < fx.fl.n; i++) {
        const replan_state *st = &fx.fl.st[i];
        *solved += planner_post(p, st);
        if (st->time_since_failure_s < next_frame) continue;
        next_frame += 1.0 / 30.0;
        const planner_plan *pl = planner_latest(p, st->time_since_failure_s);
        const uint64_t ph = plan_hash(pl);
        h = hash_fnv1a(h, &ph, sizeof ph);
        if (pl->seq != seq) (*shown)++;
        seq = pl->seq;
        /* Shown no earlier than the latency after its state. */
        if (pl->seq) CHECK(pl->age_s >= d.latency_s - 1e-9);
    }
    planner_destroy(p);
    return h;
}

TEST(deterministic_runs_give_the_same_plans)
{
    int shown[2], solved[2];
    const uint64_t a = deterministic_run(&shown[0], &solved[0]);
    const uint64_t b = deterministic_run(&shown[1], &solved[1]);
    printf("deterministic: %d plans solved, %d shown; hashes %016llx and %016llx\n", solved[0],
           shown[0], (unsigned long long)a, (unsigned long long)b);
    /* Re-plans every 0.1 s over 3 s of flight, each shown 0.1 s after its state. */
    CHECK(solved[0] >= 29 && solved[0] <= 32);
    CHECK(shown[0] >= solved[0] - 2);
    CHECK(a == b && solved[0] == solved[1] && shown[0] == shown[1]);
}

/* How many of this process's threads run at nice value n (Linux: /proc/self/task/<tid>/stat,
 * whose 19th field is the nice value; -1 without /proc). */
static int threads_at_nice(int n)
{
    DIR *d = opendir("/proc/self/task");
    if (!d) return -1;
    int count = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (e->d_name[0] == '.') continue;
        char path[300], line[1024];
        snprintf(path, sizeof path, "/proc/self/task/%s/stat", e->d_name);
        FILE *f = fopen(path, "r");
        if (!f) continue;
        const bool got = fgets(line, sizeof line, f) != NULL;
        fclose(f);
        const char *p = got ? strrchr(line, ')') : NULL; /* the name may hold spaces */
        if (!p) continue;
        int field = 2, nice = 0;
        for (const char *tok = strtok(line + (p - line) + 1, " "); tok; tok = strtok(NULL, " "))
            if (++field == 19) {
                nice = atoi(tok);
                break;
            }
        count += field == 19 && nice == n;
    }
    closedir(d);
    return count;
}

TEST(the_solver_thread_alone_runs_at_its_nice_value)
{
    /* The default (10) lowers the solver thread's priority so that the window's frames come
     * first (bench/fly); the owner's thread keeps its own. */
    planner_def d;
    planner_setup(&d, fx.sc, PLANNER_ASYNC);
    CHECK(d.thread_nice == 10);
    const int before = threads_at_nice(10);
    if (before < 0 || getpriority(PRIO_PROCESS, 0) != 0) {
        printf("     skipped: no /proc/self/task, or the test itself not at nice 0\n");
        return;
    }
    planner *p = make(&d);
    if (!p) return;
    const replan_state *st = &fx.fl.st[0];
    planner_post(p, st);
    const planner_plan *pl = wait_for(p, st->time_since_failure_s, st->time_since_failure_s);
    CHECK(pl->seq > 0);
    CHECK_MSG(threads_at_nice(10) == before + 1,
              "%d threads at nice 10 with the planner, %d before", threads_at_nice(10), before);
    planner_destroy(p);
    CHECK(threads_at_nice(10) == before);
}

int main(void)
{
    CHECK(world_system_init() == 0);
    fx.sc = tk_scenario("scenarios/default.json");
    if (!fx.sc) return TESTKIT_DONE();
    CHECK(fly(fx.sc, 3.0, &fx.fl));
    RUN(async_publishes_the_newest_states_plans);
    RUN(offered_states_are_planned_at_instants_from_the_newest);
    RUN(failed_bad_and_old_plans_are_stale);
    RUN(a_lost_verdict_stays_current_longer);
    RUN(a_long_solve_gives_way_to_a_newer_state_with_no_safe_landing);
    RUN(emulated_shows_plans_their_iterations_later);
    RUN(deterministic_runs_give_the_same_plans);
    RUN(the_solver_thread_alone_runs_at_its_nice_value);
    free(fx.fl.st);
    free(fx.sc);
    world_system_close();
    return TESTKIT_DONE();
}
