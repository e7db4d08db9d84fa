/* job.c: the window's background work (see job.h). A mutex guards the queue and the done
 * condition; progress, cancel and done are atomics, so that the polls of a frame never wait. */
#define _POSIX_C_SOURCE 200809L
#include "app/run/job.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim/base/clock.h"

#define PROGRESS_SCALE 1000000 /* progress kept in millionths */

struct job_ctx {
    job *j;
};

struct job {
    job_runner *r;
    const char *name;
    job_fn fn;
    void *arg;
    job *next; /* in the queue */
    atomic_int progress;
    atomic_bool cancel, done;
    int result;    /* written by the worker before done */
    double wall_s; /* likewise */
};

struct job_runner {
    pthread_mutex_t mu;
    pthread_cond_t work, finished;
    job *head, *tail;
    job *running; /* the worker's, between taking it and its done */
    bool stop;
    pthread_t thread;
};

static void *worker(void *arg)
{
    job_runner *r = arg;
    pthread_mutex_lock(&r->mu);
    for (;;) {
        while (!r->head && !r->stop) pthread_cond_wait(&r->work, &r->mu);
        job *j = r->head;
        if (!j) break; /* stopping, and nothing left */
        r->head = j->next;
        if (!r->head) r->tail = NULL;
        r->running = j;
        pthread_mutex_unlock(&r->mu);
        job_ctx ctx = {.j = j};
        const double t0 = clock_monotonic_s();
        const int result = j->fn(&ctx, j->arg);
        pthread_mutex_lock(&r->mu);
        j->result = result;
        j->wall_s = clock_monotonic_s() - t0;
        atomic_store_explicit(&j->progress, PROGRESS_SCALE, memory_order_relaxed);
        r->running = NULL;
        atomic_store_explicit(&j->done, true, memory_order_release);
        pthread_cond_broadcast(&r->finished); /* j is not touched after this */
    }
    pthread_mutex_unlock(&r->mu);
    return NULL;
}

job_runner *job_runner_create(char *err, size_t err_size)
{
    job_runner *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, err_size, "out of memory");
        return NULL;
    }
    pthread_mutex_init(&r->mu, NULL);
    pthread_cond_init(&r->work, NULL);
    pthread_cond_init(&r->finished, NULL);
    const int e = pthread_create(&r->thread, NULL, worker, r);
    if (e) {
        snprintf(err, err_size, "cannot start the background thread: %s", strerror(e));
        pthread_cond_destroy(&r->finished);
        pthread_cond_destroy(&r->work);
        pthread_mutex_destroy(&r->mu);
        free(r);
        return NULL;
    }
    return r;
}

void job_runner_destroy(job_runner *r)
{
    if (!r) return;
    pthread_mutex_lock(&r->mu);
    for (job *j = r->head; j; j = j->next) atomic_store(&j->cancel, true);
    if (r->running) atomic_store(&r->running->cancel, true);
    r->stop = true;
    pthread_cond_signal(&r->work);
    pthread_mutex_unlock(&r->mu);
    pthread_join(r->thread, NULL); /* the queue runs out first: every job is done */
    pthread_cond_destroy(&r->finished);
    pthread_cond_destroy(&r->work);
    pthread_mutex_destroy(&r->mu);
    free(r);
}

job *job_start(job_runner *r, const char *name, job_fn fn, void *arg)
{
    job *j = calloc(1, sizeof *j);
    if (!j) return NULL;
    j->r = r;
    j->name = name ? name : "job";
    j->fn = fn;
    j->arg = arg;
    atomic_init(&j->progress, 0);
    atomic_init(&j->cancel, false);
    atomic_init(&j->done, false);
    pthread_mutex_lock(&r->mu);
    if (r->tail)
        r->tail->next = j;
    else
        r->head = j;
    r->tail = j;
    if (r->stop) atomic_store(&j->cancel, true); /* the runner is going: run it out at once */
    pthread_cond_signal(&r->work);
    pthread_mutex_unlock(&r->mu);
    return j;
}

void job_set_progress(job_ctx *ctx, double fraction)
{
    const double f = fraction < 0.0 ? 0.0 : (fraction > 1.0 ? 1.0 : fraction);
    atomic_store_explicit(&ctx->j->progress, (int)(f * PROGRESS_SCALE + 0.5), memory_order_relaxed);
}

bool job_cancelled(const job_ctx *ctx)
{
    return atomic_load_explicit(&ctx->j->cancel, memory_order_relaxed);
}

double job_progress(const job *j)
{
    return (double)atomic_load_explicit(&j->progress, memory_order_relaxed) / PROGRESS_SCALE;
}

void job_cancel(job *j)
{
    if (j) atomic_store_explicit(&j->cancel, true, memory_order_relaxed);
}

bool job_done(const job *j)
{
    return atomic_load_explicit(&j->done, memory_order_acquire);
}

int job_result(const job *j)
{
    return job_done(j) ? j->result : -1;
}

const char *job_name(const job *j)
{
    return j->name;
}

double job_wall_s(const job *j)
{
    return job_done(j) ? j->wall_s : 0.0;
}

int job_wait(job *j)
{
    if (!job_done(j)) {
        job_runner *r = j->r;
        pthread_mutex_lock(&r->mu);
        while (!atomic_load_explicit(&j->done, memory_order_acquire))
            pthread_cond_wait(&r->finished, &r->mu);
        pthread_mutex_unlock(&r->mu);
    }
    return j->result;
}

void job_release(job *j)
{
    if (!j) return;
    if (!job_done(j)) {
        job_cancel(j);
        job_wait(j);
    }
    free(j);
}
