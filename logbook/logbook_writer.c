/* logbook_writer.c: see logbook_writer.h. One mutex guards the queue, the errors and the
 * counts; a condition variable wakes the thread for work and the caller when it is idle. */
#define _POSIX_C_SOURCE 200809L
#include "logbook/logbook_writer.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "logbook/logbook_internal.h"

#define ERRORS_MAX 8
#define ATTEMPTS   4

/* The strings of a start and an end, owned. */
enum {
    F_UID,
    F_STARTED,
    F_TRAINEE,
    F_LESSON,
    F_SCEN,
    F_SCEN_NAME,
    F_SCEN_HASH,
    F_HELI,
    F_HELI_HASH,
    F_VERSION,
    F_DEVICE,
    F_FAILURE,
    F_RECORDING,
    E_SUMMARY,
    E_STATE,
    E_ENDED,
    E_RECORDING,
    E_HASH,
    E_DEBRIEF,
    E_FLARE,
    N_FIELDS
};

typedef struct job {
    struct job *next;
    bool finish;
    char *f[N_FIELDS];
    int recording_partial;
    logbook_lock lock;
} job;

struct logbook_writer {
    logbook *lb;
    pthread_t thread;
    pthread_mutex_t mu;
    pthread_cond_t work, idle;
    job *head, *tail;
    bool busy, stopping;
    long written, failed;
    logbook_error errors[ERRORS_MAX];
    int n_errors;
};

static void free_job(job *j)
{
    for (int i = 0; i < N_FIELDS; i++) free(j->f[i]);
    free(j);
}

static bool dup_into(job *j, int i, const char *s)
{
    if (!s) return true;
    j->f[i] = strdup(s);
    return j->f[i] != NULL;
}

static bool copy_start(job *j, const logbook_start *s)
{
    return dup_into(j, F_UID, s->uid) && dup_into(j, F_STARTED, s->started_utc) &&
           dup_into(j, F_TRAINEE, s->trainee) && dup_into(j, F_LESSON, s->lesson) &&
           dup_into(j, F_SCEN, s->scenario) && dup_into(j, F_SCEN_NAME, s->scenario_name) &&
           dup_into(j, F_SCEN_HASH, s->scenario_hash) && dup_into(j, F_HELI, s->helicopter) &&
           dup_into(j, F_HELI_HASH, s->helicopter_hash) &&
           dup_into(j, F_VERSION, s->autorot_version) && dup_into(j, F_DEVICE, s->input_device) &&
           dup_into(j, F_FAILURE, s->failure_mode) && dup_into(j, F_RECORDING, s->recording);
}

static logbook_start start_of(const job *j)
{
    return (logbook_start){.uid = j->f[F_UID],
                           .started_utc = j->f[F_STARTED],
                           .trainee = j->f[F_TRAINEE],
                           .lesson = j->f[F_LESSON],
                           .scenario = j->f[F_SCEN],
                           .scenario_name = j->f[F_SCEN_NAME],
                           .scenario_hash = j->f[F_SCEN_HASH],
                           .helicopter = j->f[F_HELI],
                           .helicopter_hash = j->f[F_HELI_HASH],
                           .autorot_version = j->f[F_VERSION],
                           .input_device = j->f[F_DEVICE],
                           .failure_mode = j->f[F_FAILURE],
                           .recording = j->f[F_RECORDING]};
}

/* One change, in its transaction: the start's row, or the end written onto it (the row
 * inserted first if the start never got in). */
static int run_job(logbook *lb, const job *j, logbook_error *err)
{
    const logbook_start s = start_of(j);
    if (!j->finish) return logbook_flight_begin(lb, &s, err);
    const logbook_end e = {.uid = j->f[F_UID],
                           .summary_json = j->f[E_SUMMARY],
                           .state = j->f[E_STATE],
                           .ended_utc = j->f[E_ENDED],
                           .recording = j->f[E_RECORDING],
                           .recording_hash = j->f[E_HASH],
                           .recording_partial = j->recording_partial,
                           .debrief = j->f[E_DEBRIEF],
                           .debrief_flare = j->f[E_FLARE]};
    if (lb_begin(lb, err)) return -1;
    if (lb_write_flight(lb, &s, &e, 2, err) || lb_commit(lb, err)) {
        lb_rollback(lb);
        return -1;
    }
    return 0;
}

static void *writer_main(void *arg)
{
    logbook_writer *w = arg;
    pthread_mutex_lock(&w->mu);
    for (;;) {
        while (!w->head && !w->stopping) pthread_cond_wait(&w->work, &w->mu);
        job *j = w->head;
        if (!j) break; /* stopping with nothing left */
        w->head = j->next;
        if (!w->head) w->tail = NULL;
        w->busy = true;
        pthread_mutex_unlock(&w->mu);
        logbook_error err = {0};
        int rc = -1;
        for (int attempt = 0; attempt < ATTEMPTS && rc != 0; attempt++) {
            if (attempt) {
                const struct timespec ts = {0, 200 * 1000 * 1000};
                nanosleep(&ts, NULL);
            }
            rc = run_job(w->lb, j, &err);
            if (rc && err.status != LOGBOOK_IO) break; /* only the machine's may pass */
        }
        /* The end is in the file: the streamed recording (stored by hash) and the lock go. A
         * failed end keeps the streamed file, and the released lock lets the next open mark
         * the flight interrupted with it. */
        if (j->finish) {
            const bool stored = rc == 0 && j->f[E_RECORDING] && j->f[F_RECORDING] &&
                                strcmp(j->f[E_RECORDING], j->f[F_RECORDING]) != 0;
            logbook_unlock_flight(&j->lock, stored);
        }
        free_job(j);
        pthread_mutex_lock(&w->mu);
        w->busy = false;
        if (rc == 0) {
            w->written++;
        } else {
            w->failed++;
            if (w->n_errors < ERRORS_MAX) w->errors[w->n_errors++] = err;
        }
        if (!w->head) pthread_cond_broadcast(&w->idle);
    }
    pthread_cond_broadcast(&w->idle);
    pthread_mutex_unlock(&w->mu);
    return NULL;
}

logbook_writer *logbook_writer_start(logbook *lb, logbook_error *err)
{
    logbook_writer *w = calloc(1, sizeof *w);
    if (!w) {
        logbook_close(lb);
        lb_fail(err, LOGBOOK_IO, "out of memory");
        return NULL;
    }
    w->lb = lb;
    pthread_mutex_init(&w->mu, NULL);
    pthread_cond_init(&w->work, NULL);
    pthread_cond_init(&w->idle, NULL);
    if (pthread_create(&w->thread, NULL, writer_main, w) != 0) {
        pthread_mutex_destroy(&w->mu);
        pthread_cond_destroy(&w->work);
        pthread_cond_destroy(&w->idle);
        logbook_close(lb);
        free(w);
        lb_fail(err, LOGBOOK_IO, "cannot start the logbook's thread");
        return NULL;
    }
    return w;
}

static void enqueue(logbook_writer *w, job *j)
{
    pthread_mutex_lock(&w->mu);
    if (w->tail)
        w->tail->next = j;
    else
        w->head = j;
    w->tail = j;
    pthread_cond_signal(&w->work);
    pthread_mutex_unlock(&w->mu);
}

int logbook_writer_begin(logbook_writer *w, const logbook_start *s)
{
    job *j = calloc(1, sizeof *j);
    if (!j) return -1;
    j->lock.fd = -1;
    if (!copy_start(j, s)) {
        free_job(j);
        return -1;
    }
    enqueue(w, j);
    return 0;
}

int logbook_writer_finish(logbook_writer *w, const logbook_start *s, const logbook_end *e,
                          logbook_lock *lock)
{
    job *j = calloc(1, sizeof *j);
    bool ok = j != NULL;
    if (j) {
        j->finish = true;
        j->lock.fd = -1;
        j->recording_partial = e->recording_partial;
        ok = copy_start(j, s) && dup_into(j, E_SUMMARY, e->summary_json) &&
             dup_into(j, E_STATE, e->state) && dup_into(j, E_ENDED, e->ended_utc) &&
             dup_into(j, E_RECORDING, e->recording) && dup_into(j, E_HASH, e->recording_hash) &&
             dup_into(j, E_DEBRIEF, e->debrief) && dup_into(j, E_FLARE, e->debrief_flare);
    }
    if (!ok) {
        if (j) free_job(j);
        if (lock) logbook_unlock_flight(lock, false);
        return -1;
    }
    if (lock) {
        j->lock = *lock;
        lock->fd = -1;
    }
    enqueue(w, j);
    return 0;
}

void logbook_writer_wait(logbook_writer *w)
{
    pthread_mutex_lock(&w->mu);
    while (w->head || w->busy) pthread_cond_wait(&w->idle, &w->mu);
    pthread_mutex_unlock(&w->mu);
}

bool logbook_writer_take_error(logbook_writer *w, logbook_error *err)
{
    pthread_mutex_lock(&w->mu);
    const bool have = w->n_errors > 0;
    if (have) {
        *err = w->errors[0];
        memmove(w->errors, w->errors + 1, (size_t)(w->n_errors - 1) * sizeof w->errors[0]);
        w->n_errors--;
    }
    pthread_mutex_unlock(&w->mu);
    return have;
}

void logbook_writer_counts(logbook_writer *w, long *written, long *failed)
{
    pthread_mutex_lock(&w->mu);
    *written = w->written;
    *failed = w->failed;
    pthread_mutex_unlock(&w->mu);
}

int logbook_writer_stop(logbook_writer *w, logbook_error *err)
{
    if (!w) return 0;
    pthread_mutex_lock(&w->mu);
    w->stopping = true;
    pthread_cond_signal(&w->work);
    pthread_mutex_unlock(&w->mu);
    pthread_join(w->thread, NULL);
    const int rc = w->n_errors ? -1 : 0;
    if (rc && err) *err = w->errors[0];
    logbook_close(w->lb);
    pthread_mutex_destroy(&w->mu);
    pthread_cond_destroy(&w->work);
    pthread_cond_destroy(&w->idle);
    free(w);
    return rc;
}
