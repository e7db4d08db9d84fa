/* planner.h: the live ghost's planner: one landing problem (replan.h) re-planned from the
 * helicopter's latest state, its plans published for the flight loop (issue 12).
 *
 * Each plan carries E* (the smallest touchdown ellipse still reachable from its state: E* <= 1
 * means a safe landing still exists), its state's time, its age, the solve's status and
 * iterations, and the trajectory the ghost flies from that state. A solve that fails (or a
 * state that cannot be planned) is published as such: the plan keeps the last good trajectory
 * and E* but is marked stale, as is a plan older than max_age_s (max_age_lost_s for one that
 * found no safe landing). REPLAN_TOO_SHORT (the last second of the flare) keeps the last good
 * plan too, without marking it stale: only its age does. REPLAN_LOST (no safe landing,
 * certified without a solve) is a good plan whose E* is a lower bound; REPLAN_KEPT (no safe
 * landing still, the re-plan unconverged within its budget) keeps the last plan, which ages as
 * if no re-plan had come. Times are flight seconds
 * since the failure; the plan's heights are height_ref_m - z and its distances are from its state's
 * position (replan.h).
 *
 * Three modes:
 * - PLANNER_ASYNC (the window): a solver thread of the planner's own owns the replan; the
 *   flight loop posts every state it likes (planner_post: a mailbox of one, the newest state
 *   wins) and takes the newest plan between frames (planner_latest). Neither call waits for a
 *   solve: each holds the planner's mutex only to copy a state or to swap two plan buffers
 *   (triple buffering: the consumer's, the latest published, the solver's own). At each of its
 *   iterations the solver looks at the mailbox: a newer state that the height-rate bound
 *   certifies has no safe landing (replan_state_lost_bound) makes it give the solve in hand up
 *   (never shown; planner_plan.given_up counts it) and answer that state at once.
 * - PLANNER_DETERMINISTIC (headless replay and sim): no thread. planner_post solves in the
 *   caller, blocking, when the state's time reaches the next multiple of replan_every_s, and the
 *   plan becomes visible to planner_latest latency_s of flight time after its state, as if the
 *   solve had taken exactly that long. Nothing depends on the wall clock (the iteration limits
 *   bound the solves, not a time limit), so the same flight gives the same plans on any machine,
 *   bit for bit; only solve_time_s and solve_cpu_s differ.
 * - PLANNER_EMULATED (benches): the ASYNC chain with the solver's time emulated (planner_mode),
 *   a solve given up likewise at the emulated iteration after such a state is offered.
 *
 * Threading contract: a planner is used from one thread, its owner's (the flight loop), which
 * calls every function below; in PLANNER_ASYNC the planner's own solver thread is the only
 * other one, and it touches nothing of the caller's. The plan planner_latest returns stays
 * valid and unchanged until the owner's next planner_latest, planner_reset or planner_destroy.
 * Debian's IPOPT (sequential MUMPS) solves one problem at a time per process: one planner per
 * process, and no other IPOPT solve while it runs (the planner's problem runs threads = 1).
 *
 * A real-time loop (the window):
 *     planner_def d; planner_def_from_scenario(&d, sc);          (ASYNC is the default)
 *     planner *p = planner_create(&d, err, sizeof err);
 *     each physics step after the failure:  replan_state st;
 *         if (replan_state_from_snapshot(session_snapshot(s), sc->pilot_delay_s, &st) == 0)
 *             planner_post(p, &st);                              (cheap: a copy under a mutex)
 *     each frame: const planner_plan *pl = planner_latest(p, t_since_failure);
 *         pl->stale ? "unknown" : pl->e_star for the gauge; the ghost flies pl->traj
 *         (if pl->has_trajectory) at t_since_failure, placed at the helicopter's position at
 *         pl->state_time_s (h = pl->height_ref_m - z, x = x_then + distance_m);
 *     a new flight: planner_reset(p); at the end: planner_destroy(p) (joins the thread).
 * A headless run: the same with d.mode = PLANNER_DETERMINISTIC, posting every step (only the
 * re-plan instants solve) and calling planner_latest at each frame or telemetry row.
 */
#ifndef AUTOROT_PLANNER_H
#define AUTOROT_PLANNER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "sim/optimal/replan.h"

typedef enum planner_mode {
    PLANNER_ASYNC = 0,     /* a solver thread; the newest state wins */
    PLANNER_DETERMINISTIC, /* solves at fixed flight times, shown a fixed time later */
    PLANNER_EMULATED,      /* the window's ASYNC chain on flight time, for benches: no thread;
                              offered states (planner_offer) go to a mailbox as in ASYNC, and a
                              solve starts when the emulated solver is free, blocking in the
                              caller, its plan shown emulated_s_per_iteration per iteration
                              later, the solver busy until then: what the window's gauge would
                              show on a processor of that speed, whatever the machine's load */
} planner_mode;

/* Fill with planner_def_default (or planner_def_from_scenario), then change fields
 * (sim/model/def_stamp.h). */
typedef struct planner_def {
    unsigned stamp;        /* set by planner_def_default (DEF_STAMP); do not set */
    replan_def replan;     /* the landing problem (replan_def_from_scenario's) */
    planner_mode mode;     /* default PLANNER_ASYNC */
    double max_age_s;      /* a plan whose state is older than this is stale (default 0.5 s) */
    double max_age_lost_s; /* a plan that found no safe landing (E* > 1) stays current up to
                              this old (default INFINITY: until the next plan, since no safe
                              landing does not come back within the limits: planner.c; at
                              least max_age_s) */
    int thread_nice;       /* ASYNC, Linux: the solver thread's nice value, 0 to 19 (default 10:
                              on two cores with llvmpipe the window's frame time p99 with the
                              planner was 1.05-1.08x its figure without, against 1.12-1.17x at
                              0; unlike SCHED_IDLE or 19, 10 still gets a share of a machine
                              that other programs keep busy: bench/fly) */
    double replan_every_s; /* DETERMINISTIC: re-plan at multiples of this (default 0.1 s) */
    double latency_s;      /* DETERMINISTIC: a plan is shown this long after its state
                              (default 0.1 s, about a re-plan's latency on two cores) */
    double emulated_s_per_iteration; /* EMULATED: a solve's time per IPOPT iteration (at
                                        least 1 ms a solve; default 8.5 ms, the quiet
                                        development machine's: planner.c) */
} planner_def;

void planner_def_default(planner_def *d);
/* planner_def_default with replan_def_from_scenario(sc). */
void planner_def_from_scenario(planner_def *d, const scenario *sc);

typedef struct planner_plan {
    uint64_t seq;         /* 1, 2, ... in publication order; 0: no plan yet */
    replan_status status; /* the latest solve's */
    bool has_trajectory;  /* a good plan exists: this solve's or the last good one's */
    bool stale;           /* no plan, a failed solve or bad state, or older than max_age_s */
    double e_star;        /* the good plan's E* (-1 without one) */
    bool e_star_bounded;  /* ASYNC and EMULATED: that E* is an upper bound, a safe landing found
                             on the way to the optimum (replan_def.certify_safe_iterations) */
    double state_time_s;  /* the good plan's state's time since the failure */
    double age_s;         /* the now of planner_latest minus state_time_s */
    double solved_time_s; /* the latest solve's state's time (the good plan's, or later) */
    int iterations;       /* the latest solve's */
    int given_up;         /* ASYNC and EMULATED: the solves given up since the plan before, each
                             for a newer state the height-rate bound found lost (planner.c) */
    double solve_time_s;  /* the latest solve's wall-clock time (not deterministic) */
    double solve_cpu_s;   /* its processor time on the solving thread (likewise) */
    double height_ref_m;  /* the trajectory's heights are height_ref_m - z */
    trajectory traj;      /* the good plan, from state_time_s to its touchdown (owned) */
    char message[256];    /* the latest solve's (replan_result.message) */
} planner_plan;

typedef struct planner planner;

/* Returns NULL with a message if the definition is out of range, the problem cannot be made or
 * the thread cannot be started. */
planner *planner_create(const planner_def *def, char *err, size_t err_size);
/* Stops the solver thread (after its current solve) and frees everything. */
void planner_destroy(planner *p);

/* Hands the planner the helicopter's state now. ASYNC: into the mailbox (replacing an unread
 * one), returns 0 at once. DETERMINISTIC: if st's time has reached the next re-plan instant,
 * solves now and returns 1; else returns 0. */
int planner_post(planner *p, const replan_state *st);

/* Offers the state now, to be planned at the re-plan instants only (every replan_every_s of
 * flight): DETERMINISTIC, planner_post. ASYNC: a state at or past the next instant is posted;
 * until the solver takes it (it is busy with an earlier one), each later state offered replaces
 * it, so that the solver, once free, plans from the newest; then nothing until the next
 * instant. So the solver idles between solves (a state every step would keep it busy) and
 * makes no more solves than there are instants. Returns planner_post's value, or 0. */
int planner_offer(planner *p, const replan_state *st);

/* The newest plan visible at flight time now_s (seconds since the failure), its age and
 * staleness for now_s. Never NULL (seq 0 before the first plan). Owned by the planner. */
const planner_plan *planner_latest(planner *p, double now_s);

/* A new flight: forgets every plan and the mailbox; the next solve starts cold. */
void planner_reset(planner *p);

const planner_def *planner_get_def(const planner *p);

#endif
