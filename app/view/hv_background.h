/* hv_background.h: the H-V inset's diagram computed in the background, for the window (`autorot
 * fly`), which must never wait for it: hv_cache_compute (app/view/hv_cache.h) on a job runner
 * of its own (app/run/job.h), polled from the frame.
 *
 * Why a runner of its own: the cockpit's runner does the ghost's solve and each flight's finish,
 * one job at a time, and a diagram of 10 to 30 s queued there would hold the next flight behind
 * it. This runner's worker does nothing but wait on the diagram's child process (`autorot hv`,
 * polled every 0.1 s, its progress lines passed on); the processor time is the child's, at nice
 * 10 (hv_cache_def.nice), so the window's own threads keep theirs. Its IPOPT is the child's too:
 * nothing here solves beside the live ghost.
 *
 * One computation at a time, for the scenario loaded: hv_background_start for a new key cancels
 * the one in hand (its child stopped, its temporary removed) before the new one starts; for the
 * key in hand it does nothing (scenarios of one helicopter, weight and density altitude share a
 * diagram). hv_background_poll, each frame, says how it goes ("boundary 0/12") and hands the
 * entry over once, when it is done. Every call is from the owner's thread (the window's); the
 * worker touches only its job's record (its progress under a mutex, its cancel an atomic).
 * Nothing prints; messages come back in the report.
 */
#ifndef AUTOROT_APP_HV_BACKGROUND_H
#define AUTOROT_APP_HV_BACKGROUND_H

#include <stdbool.h>
#include <stddef.h>

#include "app/view/hv_cache.h"

typedef struct hv_background hv_background;

typedef enum hv_background_state {
    HV_BACKGROUND_IDLE = 0,  /* nothing started (or collected already) */
    HV_BACKGROUND_COMPUTING, /* the child runs (or waits for the cancelled one before it) */
    HV_BACKGROUND_DONE,      /* computed and kept: the report's entry */
    HV_BACKGROUND_FAILED,    /* the computation failed (the report's msg): nothing kept */
    HV_BACKGROUND_CANCELLED, /* stopped (hv_background_cancel, or another key started) */
} hv_background_state;

/* "idle", "computing", "done", "failed", "cancelled". */
const char *hv_background_state_name(hv_background_state s);

/* What a poll says. */
typedef struct hv_background_report {
    hv_background_state state;
    char key[17];         /* the computation's (empty when IDLE) */
    char progress[96];    /* COMPUTING: the child's last stage, "boundary 0/12" ("" before it) */
    bool finished;        /* this poll collected it (DONE, FAILED, CANCELLED): said once */
    hv_cache_entry entry; /* DONE and finished: the caller's now (hv_cache_entry_free) */
    char msg[1024];       /* FAILED: why */
    double wall_s;        /* finished: the computation's wall time */
} hv_background_report;

/* The background and its worker thread. Returns NULL with msg (no thread, out of memory). */
hv_background *hv_background_create(char *msg, size_t msg_size);
/* Cancels what runs, waits for it (at most about 0.1 s and the child's exit) and frees. */
void hv_background_destroy(hv_background *b);

/* Starts computing d's entry (d and its strings are copied), unless d's key is the one being
 * computed. Returns 1 started, 0 already computing that key, -1 with msg (d's scenario does
 * not load, no cache directory, out of memory). */
int hv_background_start(hv_background *b, const hv_cache_def *d, char *msg, size_t msg_size);
/* Stops the computation in hand (the next poll reports it CANCELLED, finished). */
void hv_background_cancel(hv_background *b);
/* How it goes; never waits. Fills r (the entry only when finished and DONE). */
void hv_background_poll(hv_background *b, hv_background_report *r);

#endif
