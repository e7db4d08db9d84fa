/* live_replan.h: a flight flown headless with the live ghost beside it, the one loop that
 * `autorot sim --live-ghost`, `autorot replay` and the window's debrief share, so that they
 * cannot disagree.
 *
 * live_replan_fly steps a session to its end and feeds a live ghost (app/view/live_ghost.h)
 * after every step, exactly as sim always did: the same flight gives the same plans, gauge,
 * E*(t) and loss wherever it is flown. live_replan_recording is the window's debrief: a flight's
 * own recording flown again by the recorded pilot, as `autorot sim SCENARIO --pilot
 * recorded:REC.csv --live-ghost` flies it (the same session definition, aerodynamics and
 * deterministic planner), so that the debrief's words and the logbook's entry are sim's, whatever
 * the window's asynchronous gauge showed in flight.
 *
 * Both report progress (the fraction of the expected steps flown) and stop at a cancel between
 * steps, through hooks polled every step. Nothing here prints or keeps global state: safe to
 * call on a worker thread, which brackets the call with world_thread_init and
 * world_thread_close (ODE's per-thread data); IPOPT solves one problem at a time per process, so
 * the caller makes sure that nothing else solves meanwhile (the window runs it as its one
 * background job, with the in-flight planner gone). Units SI; times since the failure.
 */
#ifndef AUTOROT_APP_LIVE_REPLAN_H
#define AUTOROT_APP_LIVE_REPLAN_H

#include <stdbool.h>
#include <stddef.h>

#include "app/view/live_ghost.h"
#include "sim/files/file_error.h"
#include "sim/files/scenario.h"
#include "sim/world/session.h"

/* What a caller hears of the flight as it goes; every member may be NULL (or 0). */
typedef struct live_replan_hooks {
    void *ctx;
    /* After each step (and its live ghost's): 0, or -1 with msg to stop (replay: its frames). */
    int (*on_step)(void *ctx, const session *s, char *msg, size_t msg_size);
    /* The fraction of expected_steps flown, 0 to 1, at most every 100 steps. */
    void (*progress)(void *ctx, double fraction);
    long expected_steps;
    /* Polled every step: true stops the flight (live_replan_fly returns 1). */
    bool (*cancelled)(void *ctx);
} live_replan_hooks;

/* Steps s until it is no longer running, feeding g (NULL: no live ghost) after every step that
 * did not fail. Returns 0 with *status (SESSION_DONE, or SESSION_ERROR with the summary's
 * message), 1 when cancelled, -1 with msg (out of memory for the live ghost's record, or
 * on_step's error). */
int live_replan_fly(session *s, live_ghost *g, const live_replan_hooks *h, session_status *status,
                    char *msg, size_t msg_size);

/* The window's debrief: what live_replan_recording made. */
typedef struct live_replan {
    live_ghost *ghost;       /* deterministic, with the flight's plans and statistics (owned) */
    session_status status;   /* the flight's end (SESSION_DONE or SESSION_ERROR) */
    session_summary summary; /* its summary (the telemetry hash: the window's flight's) */
    bool partial;            /* the recording was cut short and the flight flew what it holds */
} live_replan;

/* Flies sc again from the recording at path (aerodynamics aero, as its header and the window
 * flew it) with a new deterministic live ghost. Returns 0 with out filled (live_replan_free),
 * 1 when cancelled (out empty), -1 with msg, or 2 with ferr (bad input: a recording that is not
 * this scenario's, or too short for the flight it starts). */
int live_replan_recording(const scenario *sc, model_aero aero, const char *path,
                          const live_replan_hooks *h, live_replan *out, file_error *ferr, char *msg,
                          size_t msg_size);
void live_replan_free(live_replan *r);

#endif
