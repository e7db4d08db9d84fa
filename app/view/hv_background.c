/* hv_background.c: the H-V diagram computed in the background (see hv_background.h). */
#define _POSIX_C_SOURCE 200809L
#include "app/view/hv_background.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "app/run/job.h"

#define RETIRED_MAX 8 /* cancelled computations not yet run out (N pressed in a row) */

/* One computation: its own copy of the definition, its cancel, its progress (the worker writes
 * it under mu, the poll reads it), and what hv_cache_compute returned (the owner's once the job
 * is done). */
typedef struct bg_rec {
    hv_cache_def d;
    char scenario[HV_CACHE_PATH_MAX], dir[HV_CACHE_PATH_MAX], exe[HV_CACHE_PATH_MAX];
    char key[17];
    atomic_int cancel;
    pthread_mutex_t mu;
    char progress[96];
    hv_cache_status st;
    hv_cache_entry e;
    char msg[1024];
    job *j;
} bg_rec;

struct hv_background {
    job_runner *runner;
    bg_rec *cur;
    bg_rec *retired[RETIRED_MAX];
    int n_retired;
};

const char *hv_background_state_name(hv_background_state s)
{
    static const char *const names[] = {"idle", "computing", "done", "failed", "cancelled"};
    return s <= HV_BACKGROUND_CANCELLED ? names[s] : "?";
}

static void rec_free(bg_rec *r)
{
    if (!r) return;
    job_release(r->j); /* waits if it still runs (callers cancel first) */
    hv_cache_entry_free(&r->e);
    pthread_mutex_destroy(&r->mu);
    free(r);
}

static void rec_cancel(bg_rec *r)
{
    atomic_store(&r->cancel, 1);
    job_cancel(r->j);
}

/* ---- The worker's side ----------------------------------------------------------------------- */

static void on_progress(void *ctx, const char *stage, int done, int total)
{
    bg_rec *r = ctx;
    pthread_mutex_lock(&r->mu);
    snprintf(r->progress, sizeof r->progress, "%.60s %d/%d", stage, done, total);
    pthread_mutex_unlock(&r->mu);
}

static int run(job_ctx *ctx, void *arg)
{
    bg_rec *r = arg;
    if (job_cancelled(ctx) || atomic_load(&r->cancel)) { /* cancelled before its turn */
        r->st = HV_CACHE_CANCELLED;
        return 0;
    }
    r->st = hv_cache_compute(&r->d, on_progress, r, &r->cancel, &r->e, r->msg, sizeof r->msg);
    return 0;
}

/* ---- The owner's side ------------------------------------------------------------------------ */

hv_background *hv_background_create(char *msg, size_t msg_size)
{
    hv_background *b = calloc(1, sizeof *b);
    if (!b) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    b->runner = job_runner_create(msg, msg_size);
    if (!b->runner) {
        free(b);
        return NULL;
    }
    return b;
}

void hv_background_destroy(hv_background *b)
{
    if (!b) return;
    if (b->cur) rec_cancel(b->cur);
    for (int i = 0; i < b->n_retired; i++) rec_cancel(b->retired[i]);
    job_runner_destroy(b->runner); /* runs every job out: each is done after this */
    rec_free(b->cur);
    for (int i = 0; i < b->n_retired; i++) rec_free(b->retired[i]);
    free(b);
}

/* The cancelled computations that have run out, freed. */
static void reap(hv_background *b)
{
    int k = 0;
    for (int i = 0; i < b->n_retired; i++) {
        if (job_done(b->retired[i]->j))
            rec_free(b->retired[i]);
        else
            b->retired[k++] = b->retired[i];
    }
    b->n_retired = k;
}

static void retire(hv_background *b)
{
    bg_rec *r = b->cur;
    b->cur = NULL;
    if (!r) return;
    rec_cancel(r);
    reap(b);
    if (b->n_retired == RETIRED_MAX) { /* the oldest must be near its end: wait for it */
        rec_free(b->retired[0]);
        memmove(b->retired, b->retired + 1, (RETIRED_MAX - 1) * sizeof b->retired[0]);
        b->n_retired--;
    }
    b->retired[b->n_retired++] = r;
}

int hv_background_start(hv_background *b, const hv_cache_def *d, char *msg, size_t msg_size)
{
    char key[17], path[HV_CACHE_PATH_MAX];
    if (hv_cache_key(d, key, path, sizeof path, msg, msg_size)) return -1;
    if (b->cur && !strcmp(b->cur->key, key) && !atomic_load(&b->cur->cancel)) return 0;
    retire(b);
    bg_rec *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    pthread_mutex_init(&r->mu, NULL);
    atomic_init(&r->cancel, 0);
    r->d = *d;
    snprintf(r->scenario, sizeof r->scenario, "%s", d->scenario_path);
    r->d.scenario_path = r->scenario;
    if (d->dir) {
        snprintf(r->dir, sizeof r->dir, "%s", d->dir);
        r->d.dir = r->dir;
    }
    if (d->exe) {
        snprintf(r->exe, sizeof r->exe, "%s", d->exe);
        r->d.exe = r->exe;
    }
    snprintf(r->key, sizeof r->key, "%s", key);
    r->j = job_start(b->runner, "hv", run, r);
    if (!r->j) {
        snprintf(msg, msg_size, "out of memory");
        pthread_mutex_destroy(&r->mu);
        free(r);
        return -1;
    }
    b->cur = r;
    return 1;
}

void hv_background_cancel(hv_background *b)
{
    if (b->cur) rec_cancel(b->cur);
}

void hv_background_poll(hv_background *b, hv_background_report *out)
{
    memset(out, 0, sizeof *out);
    reap(b);
    bg_rec *r = b->cur;
    if (!r) return; /* IDLE */
    snprintf(out->key, sizeof out->key, "%s", r->key);
    if (!job_done(r->j)) {
        out->state = HV_BACKGROUND_COMPUTING;
        pthread_mutex_lock(&r->mu);
        snprintf(out->progress, sizeof out->progress, "%s", r->progress);
        pthread_mutex_unlock(&r->mu);
        return;
    }
    out->finished = true;
    out->wall_s = job_wall_s(r->j);
    switch (r->st) {
    case HV_CACHE_COMPUTED:
        out->state = HV_BACKGROUND_DONE;
        out->entry = r->e; /* the caller's now */
        memset(&r->e, 0, sizeof r->e);
        out->wall_s = out->entry.compute_s;
        break;
    case HV_CACHE_CANCELLED:
        out->state = HV_BACKGROUND_CANCELLED;
        break;
    default:
        out->state = HV_BACKGROUND_FAILED;
        snprintf(out->msg, sizeof out->msg, "%s", r->msg[0] ? r->msg : "the computation failed");
        break;
    }
    b->cur = NULL;
    rec_free(r);
}
