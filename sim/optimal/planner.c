/* planner.c: the live ghost's planner (see planner.h). */
#define _GNU_SOURCE /* clock_gettime; Linux: gettid, a thread's own nice value */
#include "sim/optimal/planner.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef __linux__
#include <sys/resource.h>
#include <unistd.h>
#endif

#define PLANNER_PENDING_MAX 16

/* The last good plan (a solve that planned, REPLAN_OK or REPLAN_LOST), kept across failed
 * solves. */
typedef struct planner_good {
    bool have, bounded;
    double e, t, href;
    trajectory traj;
} planner_good;

struct planner {
    planner_def def;
    replan *r;
    /* The solver's own (the solver thread's in ASYNC): the last good plan, kept across failed
     * solves, and the publication counter. */
    planner_good good;
    uint64_t seq;
    int given_up; /* the solves given up since the last plan */
    /* EMULATED: the good plan and counters as they were before the solve in hand, for giving
     * it up (planner_emulate). */
    planner_good stash;
    uint64_t stash_seq;
    int stash_given_up;
    /* The owner's. */
    planner_plan *front;
    /* ASYNC: three buffers (front, ready, back), the mailbox, under lock. */
    planner_plan bufs[3];
    planner_plan *ready, *back;
    bool ready_fresh;
    pthread_mutex_t lock;
    pthread_cond_t wake;
    pthread_t thread;
    bool started, quit, has_mail;
    replan_state mail;
    uint64_t gen, mail_gen; /* planner_reset's count: a solve of an older flight is dropped */
    /* The owner's: the next re-plan instant (planner_post in DETERMINISTIC, planner_offer in
     * ASYNC); ASYNC: the instant's state still in the mailbox, refreshed by planner_offer. */
    double next_instant_s;
    bool refreshing;
    double busy_until_s; /* EMULATED: the solver's end of its solve (flight time) */
    /* The solver's (ASYNC: its thread's): the solve in hand, and the newest mail whose bound
     * it has looked at (planner_interrupt). */
    double solving_t, checked_t;
    uint64_t solving_gen;
    double solve_start_s; /* EMULATED: the solve in hand's start (flight time) */
    /* DETERMINISTIC and EMULATED: the plans solved but not yet shown. */
    int n_pending;
    planner_plan pending[PLANNER_PENDING_MAX];
    double visible_at_s[PLANNER_PENDING_MAX];
};

void planner_def_default(planner_def *d)
{
    memset(d, 0, sizeof *d);
    d->stamp = DEF_STAMP;
    replan_def_default(&d->replan);
    d->mode = PLANNER_ASYNC;
    d->max_age_s = 0.5;
    /* Why a lost verdict stays current until the next plan: by the principle of optimality,
     * from a state with no safe landing a flight that keeps within the limits reaches only
     * states with none (any safe landing from where it arrives, joined to the way it came, would
     * be one from where it started), so "no safe landing" stays true while the next plan is on
     * its way, however long it takes; only a flight beyond the limits (a pull past the load
     * factor limit, a pitch beyond the attitude limits) could find one again, which that plan
     * shows. Holding such a verdict errs only on the cautious side (it may say "no safe landing"
     * a moment after a pilot beyond the limits found one, never the reverse). The re-plans of a
     * hopeless state are the longest (a cold solve at each change of the optimum's character,
     * 100 to 180 iterations from a low hover with the lever held, each within
     * replan_def.max_iterations_lost_total, 145 in the gauge's: 1.2 s at the quiet machine's
     * 8.5 ms an iteration), and some in a row do not converge (the R22's 100 ft hover: three,
     * the last verdict kept, REPLAN_KEPT); with a verdict that lapsed after 3 s, the 300 ft
     * hover flown by the flight-test pilot (no safe landing from the failure on) showed the
     * gauge unknown 1.9 s of its flight. */
    d->max_age_lost_s = INFINITY;
    d->thread_nice = 10;
    d->replan_every_s = 0.1;
    d->latency_s = 0.1;
    /* The 2-core development machine, quiet (load 0.5): a solve's processor time per iteration
     * over bench_planner's hard flights, 8.3 ms for the plans of 20 iterations or more (7 to 11
     * by flight; the warm re-plan floor 22.9 ms for 3). */
    d->emulated_s_per_iteration = 0.0085;
}

void planner_def_from_scenario(planner_def *d, const scenario *sc)
{
    planner_def_default(d);
    replan_def_from_scenario(&d->replan, sc);
}

const planner_def *planner_get_def(const planner *p)
{
    return &p->def;
}

static void plan_clear(planner_plan *pl)
{
    trajectory_free(&pl->traj);
    memset(pl, 0, sizeof *pl);
    pl->e_star = -1.0;
    pl->stale = true;
}

static void planner_forget_good(planner *p)
{
    trajectory_free(&p->good.traj);
    p->good.have = false;
}

/* A solve's result into pl (the solver's side): the good plan taken over when it solved, kept
 * from before otherwise. */
static void planner_fill(planner *p, replan_result *res, planner_plan *pl)
{
    if (res->status == REPLAN_OK || res->status == REPLAN_LOST) {
        trajectory_free(&p->good.traj);
        p->good.traj = res->traj; /* taken over */
        memset(&res->traj, 0, sizeof res->traj);
        p->good.have = true;
        p->good.e = res->e_star;
        p->good.bounded = res->status == REPLAN_OK && res->bounded;
        p->good.t = res->state_time_s;
        p->good.href = res->height_ref_m;
    }
    trajectory_free(&pl->traj);
    memset(pl, 0, sizeof *pl);
    pl->seq = ++p->seq;
    pl->status = res->status;
    pl->solved_time_s = res->state_time_s;
    pl->iterations = res->iterations;
    pl->given_up = p->given_up;
    p->given_up = 0;
    pl->solve_time_s = res->solve_time_s;
    snprintf(pl->message, sizeof pl->message, "%s", res->message);
    pl->has_trajectory = p->good.have && trajectory_copy(&pl->traj, &p->good.traj) == 0;
    pl->e_star = pl->has_trajectory ? p->good.e : -1.0;
    pl->e_star_bounded = pl->has_trajectory && p->good.bounded;
    pl->state_time_s = pl->has_trajectory ? p->good.t : res->state_time_s;
    pl->height_ref_m = pl->has_trajectory ? p->good.href : 0.0;
    pl->stale = true; /* until planner_latest ages it */
}

static double thread_cpu_s(void)
{
    struct timespec ts;
    return clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0 ? ts.tv_sec + 1e-9 * ts.tv_nsec : 0.0;
}

/* Solves st into pl. Returns false, pl untouched, when the solve was given up for a newer
 * state (planner_interrupt). */
static bool planner_solve(planner *p, const replan_state *st, planner_plan *pl)
{
    replan_result res;
    const double c0 = thread_cpu_s();
    p->solving_t = st->time_since_failure_s;
    const replan_status rs = replan_solve(p->r, st, &res);
    const double cpu = thread_cpu_s() - c0;
    if (rs != REPLAN_INTERRUPTED) {
        planner_fill(p, &res, pl);
        pl->solve_cpu_s = cpu;
    } else {
        p->given_up++;
    }
    replan_result_free(&res);
    return rs != REPLAN_INTERRUPTED;
}

/* The planner's check of the newest state while a solve is on (ASYNC: from the solver's
 * iterations, replan_set_interrupt): a newer state of the same flight that the height-rate
 * bound certifies has no safe landing ends the solve, which is then made for it at once
 * (REPLAN_LOST, no solve). A solve in hand is of an older state, and its answer would come
 * after that verdict was known: the dive's and the R22's held flight's loss, where the cold
 * solve at the loss took 0.5 to 2 s, is certified by the bound 0.2 to 0.3 s after it. Each
 * newer state is looked at once (a model evaluation). */
static bool planner_newer_lost(planner *p, const replan_state *st)
{
    if (!(st->time_since_failure_s > p->solving_t + 1e-9) ||
        st->time_since_failure_s == p->checked_t)
        return false;
    p->checked_t = st->time_since_failure_s;
    return replan_state_lost_bound(p->r, st) > 1.0;
}

static bool planner_interrupt(void *ctx)
{
    planner *p = ctx;
    pthread_mutex_lock(&p->lock);
    const bool mail = p->has_mail && p->mail_gen == p->solving_gen;
    const replan_state st = p->mail;
    pthread_mutex_unlock(&p->lock);
    return mail && planner_newer_lost(p, &st);
}

static void *planner_main(void *arg)
{
    planner *p = arg;
    uint64_t gen = 0;
#ifdef __linux__
    /* Linux gives each thread its own nice value (setpriority(2), "BUGS"): only the solver's
     * changes. Best effort: a refusal leaves it at the caller's priority. */
    if (p->def.thread_nice > 0) (void)setpriority(PRIO_PROCESS, (id_t)gettid(), p->def.thread_nice);
#endif
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (!p->quit && !p->has_mail) pthread_cond_wait(&p->wake, &p->lock);
        if (p->quit) break;
        const replan_state st = p->mail;
        const uint64_t mg = p->mail_gen;
        p->has_mail = false;
        planner_plan *back = p->back; /* the solver's alone until it publishes it */
        pthread_mutex_unlock(&p->lock);
        if (mg != gen) { /* a new flight */
            replan_reset(p->r);
            planner_forget_good(p);
            p->given_up = 0;
            gen = mg;
        }
        p->solving_gen = mg;
        const bool solved = planner_solve(p, &st, back);
        pthread_mutex_lock(&p->lock);
        if (solved && mg == p->gen) { /* else interrupted, or planner_reset came: drop it */
            p->back = p->ready;
            p->ready = back;
            p->ready_fresh = true;
        }
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

planner *planner_create(const planner_def *def, char *err, size_t err_size)
{
    if (def->stamp != DEF_STAMP) {
        snprintf(err, err_size, "the planner_def was not filled by planner_def_default");
        return NULL;
    }
    if (def->mode != PLANNER_ASYNC && def->mode != PLANNER_DETERMINISTIC &&
        def->mode != PLANNER_EMULATED) {
        snprintf(err, err_size, "planner mode %d is not async, deterministic or emulated",
                 def->mode);
        return NULL;
    }
    if (def->mode == PLANNER_EMULATED &&
        (!(def->emulated_s_per_iteration > 0.0) || !(def->replan_every_s >= 0.01))) {
        snprintf(err, err_size,
                 "emulated_s_per_iteration %g must be positive, replan_every_s %g at least 0.01 s",
                 def->emulated_s_per_iteration, def->replan_every_s);
        return NULL;
    }
    if (def->thread_nice < 0 || def->thread_nice > 19) {
        snprintf(err, err_size, "thread_nice %d out of range (0 to 19)", def->thread_nice);
        return NULL;
    }
    if (!(def->max_age_s > 0.0) || !(def->max_age_lost_s >= def->max_age_s)) {
        snprintf(err, err_size, "max_age_s %g must be positive, max_age_lost_s %g at least that",
                 def->max_age_s, def->max_age_lost_s);
        return NULL;
    }
    if (def->mode == PLANNER_DETERMINISTIC &&
        (!(def->replan_every_s >= 0.01) || !(def->latency_s >= 0.0) ||
         def->latency_s / def->replan_every_s > PLANNER_PENDING_MAX - 2)) {
        snprintf(err, err_size,
                 "replan_every_s %g (at least 0.01 s) and latency_s %g (0 to %d re-plan "
                 "intervals) out of range",
                 def->replan_every_s, def->latency_s, PLANNER_PENDING_MAX - 2);
        return NULL;
    }
    planner *p = calloc(1, sizeof *p);
    if (!p) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    p->def = *def;
    replan_def rd = def->replan;
    /* The same plans on any machine: the iteration limits bound the solves, not the clock. */
    if (def->mode != PLANNER_ASYNC) rd.ocp.max_cpu_s = 1e9;
    /* The deterministic plans (the debrief's, sim --live-ghost's) have no clock to beat: each
     * goes to its optimum, where the live ones may stop at a safe landing found on the way
     * (replan_def.certify_safe_iterations), go on past their limit while closing in
     * (max_iterations_warm_closing) or stop at a clear loss (certify_lost_above). */
    if (def->mode != PLANNER_ASYNC) rd.certify_safe_after_s = 0.0; /* no wall clock in them */
    if (def->mode == PLANNER_DETERMINISTIC) {
        rd.certify_safe_iterations = 0;
        rd.max_iterations_warm_closing = 0;
        rd.certify_lost_above = 0.0;
    }
    p->r = replan_create(&rd, err, err_size);
    if (!p->r) {
        free(p);
        return NULL;
    }
    if (def->mode == PLANNER_ASYNC) replan_set_interrupt(p->r, planner_interrupt, p);
    for (int i = 0; i < 3; i++) plan_clear(&p->bufs[i]);
    for (int i = 0; i < PLANNER_PENDING_MAX; i++) plan_clear(&p->pending[i]);
    p->front = &p->bufs[0];
    p->ready = &p->bufs[1];
    p->back = &p->bufs[2];
    if (def->mode == PLANNER_ASYNC) {
        pthread_mutex_init(&p->lock, NULL);
        pthread_cond_init(&p->wake, NULL);
        if (pthread_create(&p->thread, NULL, planner_main, p) != 0) {
            snprintf(err, err_size, "the planner's thread could not be started");
            planner_destroy(p);
            return NULL;
        }
        p->started = true;
    }
    return p;
}

void planner_destroy(planner *p)
{
    if (!p) return;
    if (p->def.mode == PLANNER_ASYNC) {
        if (p->started) {
            pthread_mutex_lock(&p->lock);
            p->quit = true;
            pthread_cond_signal(&p->wake);
            pthread_mutex_unlock(&p->lock);
            pthread_join(p->thread, NULL);
        }
        pthread_cond_destroy(&p->wake);
        pthread_mutex_destroy(&p->lock);
    }
    for (int i = 0; i < 3; i++) trajectory_free(&p->bufs[i].traj);
    for (int i = 0; i < PLANNER_PENDING_MAX; i++) trajectory_free(&p->pending[i].traj);
    trajectory_free(&p->good.traj);
    trajectory_free(&p->stash.traj);
    replan_destroy(p->r);
    free(p);
}

/* The re-plan instant after time t (instants are multiples of replan_every_s; a state that
 * arrives late skips the instants it missed). */
static double instant_after(const planner *p, double t)
{
    const double every = p->def.replan_every_s;
    return (floor(t / every + 1e-9) + 1.0) * every;
}

/* EMULATED: the solver, if free at st's time, takes the mailbox and solves it; its plan is
 * shown, and the solver free again, its emulated time later. Returns 1 when it solved. */
static int planner_emulate(planner *p, const replan_state *st)
{
    const double t = st->time_since_failure_s;
    const double spi = p->def.emulated_s_per_iteration;
    if (p->has_mail && t < p->busy_until_s - 1e-9 && p->n_pending > 0 &&
        p->visible_at_s[p->n_pending - 1] > t && planner_newer_lost(p, &p->mail)) {
        /* The solve in hand given up at its next iteration, as the ASYNC solver's check does
         * (planner_interrupt): its plan unshown, the replan and the good plan as before it. */
        plan_clear(&p->pending[--p->n_pending]);
        replan_undo(p->r);
        trajectory_free(&p->good.traj);
        p->good = p->stash; /* its trajectory taken over */
        memset(&p->stash.traj, 0, sizeof p->stash.traj);
        p->seq = p->stash_seq;
        p->given_up = p->stash_given_up + 1;
        p->busy_until_s = p->solve_start_s + ceil((t - p->solve_start_s) / spi - 1e-9) * spi;
    }
    if (!p->has_mail || t < p->busy_until_s - 1e-9 || p->n_pending == PLANNER_PENDING_MAX) return 0;
    p->has_mail = false;
    trajectory_free(&p->stash.traj);
    p->stash = p->good;
    memset(&p->stash.traj, 0, sizeof p->stash.traj);
    p->stash.have = p->good.have && trajectory_copy(&p->stash.traj, &p->good.traj) == 0;
    p->stash_seq = p->seq;
    p->stash_given_up = p->given_up;
    p->solve_start_s = t;
    planner_plan *pl = &p->pending[p->n_pending];
    planner_solve(p, &p->mail, pl);
    const double cost = fmax(1e-3, pl->iterations * spi);
    p->busy_until_s = t + cost;
    p->visible_at_s[p->n_pending] = t + cost;
    p->n_pending++;
    return 1;
}

int planner_post(planner *p, const replan_state *st)
{
    if (p->def.mode == PLANNER_EMULATED) {
        p->mail = *st;
        p->has_mail = true;
        return planner_emulate(p, st);
    }
    if (p->def.mode == PLANNER_ASYNC) {
        pthread_mutex_lock(&p->lock);
        p->mail = *st;
        p->mail_gen = p->gen;
        p->has_mail = true;
        pthread_cond_signal(&p->wake);
        pthread_mutex_unlock(&p->lock);
        return 0;
    }
    const double t = st->time_since_failure_s;
    if (!(t >= p->next_instant_s - 1e-9)) return 0;
    p->next_instant_s = instant_after(p, t);
    if (p->n_pending == PLANNER_PENDING_MAX) return 0; /* cannot happen: latency is bounded */
    planner_plan *pl = &p->pending[p->n_pending];
    planner_solve(p, st, pl);
    p->visible_at_s[p->n_pending] = t + p->def.latency_s;
    p->n_pending++;
    return 1;
}

const planner_plan *planner_latest(planner *p, double now_s)
{
    if (p->def.mode == PLANNER_ASYNC) {
        pthread_mutex_lock(&p->lock);
        if (p->ready_fresh) {
            planner_plan *t = p->front;
            p->front = p->ready;
            p->ready = t;
            p->ready_fresh = false;
        }
        pthread_mutex_unlock(&p->lock);
    } else {
        /* The newest of the pending plans whose time has come; the older ones were never
         * shown (they would have been, had the caller asked in between). */
        int k = 0;
        while (k < p->n_pending && p->visible_at_s[k] <= now_s + 1e-9) k++;
        if (k > 0) {
            planner_plan t = *p->front;
            *p->front = p->pending[k - 1];
            p->pending[k - 1] = t;
            for (int i = 0; i < k - 1; i++) {
                trajectory_free(&p->pending[i].traj);
                plan_clear(&p->pending[i]);
            }
            plan_clear(&p->pending[k - 1]);
            for (int i = k; i < p->n_pending; i++) {
                planner_plan tmp = p->pending[i - k];
                p->pending[i - k] = p->pending[i];
                p->pending[i] = tmp;
                p->visible_at_s[i - k] = p->visible_at_s[i];
            }
            p->n_pending -= k;
        }
    }
    planner_plan *pl = p->front;
    pl->age_s = pl->seq ? now_s - pl->state_time_s : 0.0;
    const double max_age = pl->e_star > 1.0 ? p->def.max_age_lost_s : p->def.max_age_s;
    pl->stale = pl->seq == 0 || !pl->has_trajectory || pl->status == REPLAN_FAILED ||
                pl->status == REPLAN_BAD_STATE || pl->age_s > max_age;
    return pl;
}

int planner_offer(planner *p, const replan_state *st)
{
    if (p->def.mode == PLANNER_EMULATED) { /* the ASYNC mailbox, on flight time */
        const double t = st->time_since_failure_s;
        if (t >= p->next_instant_s - 1e-9) {
            p->next_instant_s = instant_after(p, t);
            p->refreshing = true;
            return planner_post(p, st);
        }
        if (p->refreshing && p->has_mail) p->mail = *st;
        if (!p->has_mail) p->refreshing = false;
        return planner_emulate(p, st);
    }
    if (p->def.mode != PLANNER_ASYNC) return planner_post(p, st);
    const double t = st->time_since_failure_s;
    if (t >= p->next_instant_s - 1e-9) {
        p->next_instant_s = instant_after(p, t);
        p->refreshing = true;
        return planner_post(p, st);
    }
    if (!p->refreshing) return 0;
    pthread_mutex_lock(&p->lock);
    if (p->has_mail)
        p->mail = *st; /* the same flight's mail: its generation stands */
    else
        p->refreshing = false; /* taken: the solver is on it */
    pthread_mutex_unlock(&p->lock);
    return 0;
}

void planner_reset(planner *p)
{
    if (p->def.mode == PLANNER_ASYNC) {
        pthread_mutex_lock(&p->lock);
        p->gen++;
        p->has_mail = false;
        p->ready_fresh = false;
        pthread_mutex_unlock(&p->lock);
        p->next_instant_s = 0.0;
        p->refreshing = false;
    } else {
        replan_reset(p->r);
        planner_forget_good(p);
        for (int i = 0; i < p->n_pending; i++) plan_clear(&p->pending[i]);
        p->n_pending = 0;
        p->next_instant_s = 0.0;
        p->has_mail = p->refreshing = false;
        p->busy_until_s = 0.0;
        p->solving_t = p->checked_t = -1.0;
        p->given_up = 0;
        trajectory_free(&p->stash.traj);
    }
    plan_clear(p->front);
}
