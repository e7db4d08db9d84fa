/* logbook.c: see logbook.h. */
#define _DEFAULT_SOURCE /* realpath */
#include "app/fly/logbook.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "logbook/logbook_writer.h"

#ifndef AUTOROT_VERSION
#define AUTOROT_VERSION "unknown"
#endif

struct fly_logbook {
    logbook_writer *w;
    char path[LOGBOOK_PATH_MAX]; /* absolute */
    char dir[LOGBOOK_PATH_MAX];
    char trainee[LOGBOOK_TEXT_MAX];
    int recovered;
};

fly_logbook *fly_logbook_open(const char *path, const char *trainee, char *msg, size_t msg_size,
                              int *status)
{
    *status = 1;
    logbook_error err;
    if (trainee && logbook_trainee_name_check(trainee, &err)) {
        snprintf(msg, msg_size, "%s", err.message);
        *status = 2;
        return NULL;
    }
    fly_logbook *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(msg, msg_size, "out of memory");
        return NULL;
    }
    logbook_def d;
    logbook_def_default(&d);
    if (path)
        snprintf(f->path, sizeof f->path, "%s", path);
    else if (logbook_default_path(f->path, sizeof f->path, &err))
        goto fail;
    d.path = f->path;
    logbook *lb = logbook_open(&d, &err);
    if (!lb) goto fail;
    /* A logbook that opens but cannot take a change (a read-only folder) is refused now, before
     * the flight, rather than losing it. */
    if (logbook_check_writable(lb, &err)) {
        logbook_close(lb);
        goto fail;
    }
    f->recovered = logbook_recovered(lb);
    snprintf(f->path, sizeof f->path, "%s", logbook_path(lb));
    snprintf(f->dir, sizeof f->dir, "%s", logbook_dir(lb));
    if (trainee) snprintf(f->trainee, sizeof f->trainee, "%s", trainee);
    if ((!trainee && logbook_default_trainee(lb, f->trainee, sizeof f->trainee, &err)) ||
        logbook_use_trainee(lb, f->trainee, &err)) {
        logbook_close(lb);
        goto fail;
    }
    f->w = logbook_writer_start(lb, &err);
    if (!f->w) goto fail;
    return f;
fail:
    snprintf(msg, msg_size, "%s", err.message);
    *status = err.status == LOGBOOK_REFUSED || err.status == LOGBOOK_BAD_VALUE ? 2 : 1;
    free(f);
    return NULL;
}

const char *fly_logbook_path(const fly_logbook *lb)
{
    return lb->path;
}

const char *fly_logbook_trainee(const fly_logbook *lb)
{
    return lb->trainee;
}

int fly_logbook_recovered(const fly_logbook *lb)
{
    return lb->recovered;
}

static logbook_start start_of(const fly_logbook *lb, const logbook_entry *e)
{
    return (logbook_start){.uid = e->uid,
                           .started_utc = e->started_utc,
                           .trainee = lb->trainee,
                           .lesson = e->lesson[0] ? e->lesson : NULL,
                           .scenario = e->scenario,
                           .scenario_name = e->scenario_name,
                           .scenario_hash = e->scenario_hash,
                           .helicopter = e->helicopter,
                           .helicopter_hash = e->helicopter_hash[0] ? e->helicopter_hash : NULL,
                           .autorot_version = AUTOROT_VERSION,
                           .input_device = e->input_device,
                           .failure_mode = e->failure_mode,
                           .recording = e->lock.recording};
}

int fly_logbook_flight_start(fly_logbook *lb, const scenario *sc, const char *lesson,
                             const char *input_device, const char *failure_mode, logbook_entry *e,
                             char *msg, size_t msg_size)
{
    memset(e, 0, sizeof *e);
    e->lock.fd = -1;
    logbook_new_uid(e->uid, sizeof e->uid);
    logbook_now_utc(e->started_utc, sizeof e->started_utc);
    snprintf(e->lesson, sizeof e->lesson, "%s", lesson ? lesson : "");
    /* The scenario by absolute path, so that replay finds it from anywhere. */
    char real[4096];
    snprintf(e->scenario, sizeof e->scenario, "%.1000s",
             realpath(sc->path, real) ? real : sc->path);
    snprintf(e->scenario_name, sizeof e->scenario_name, "%.200s", sc->name);
    snprintf(e->scenario_hash, sizeof e->scenario_hash, "%016llx", (unsigned long long)sc->hash);
    snprintf(e->helicopter, sizeof e->helicopter, "%.1000s",
             realpath(sc->heli_path, real) ? real : sc->heli_path);
    if (logbook_hash_file(sc->heli_path, e->helicopter_hash)) e->helicopter_hash[0] = '\0';
    snprintf(e->input_device, sizeof e->input_device, "%s", input_device ? input_device : "");
    snprintf(e->failure_mode, sizeof e->failure_mode, "%s", failure_mode ? failure_mode : "");
    const logbook_start s = start_of(lb, e);
    /* The lock's file beside the logbook (no database: the writer's thread has it), and the
     * figures' folder. */
    logbook_error err;
    if (logbook_lock_flight(lb->path, &s, &e->lock, &err)) {
        snprintf(msg, msg_size, "%s", err.message);
        return -1;
    }
    snprintf(e->recording, sizeof e->recording, "%s", e->lock.recording);
    char figures[LOGBOOK_PATH_MAX];
    snprintf(figures, sizeof figures, "%.1000s/figures", lb->dir);
    mkdir(figures, 0777);
    snprintf(e->debrief, sizeof e->debrief, "%.900s/%s.png", figures, e->uid);
    snprintf(e->debrief_flare, sizeof e->debrief_flare, "%.900s/%s-flare.png", figures, e->uid);
    const logbook_start s2 = start_of(lb, e);
    if (logbook_writer_begin(lb->w, &s2)) {
        logbook_unlock_flight(&e->lock, false);
        snprintf(msg, msg_size, "out of memory");
        return -1;
    }
    e->started = true;
    return 0;
}

int fly_logbook_flight_finish(fly_logbook *lb, logbook_entry *e, json_t *summary, char *msg,
                              size_t msg_size)
{
    if (!e->started) return 0;
    e->started = false;
    struct stat st;
    const bool figure = stat(e->debrief, &st) == 0, flare = stat(e->debrief_flare, &st) == 0;
    /* The recording under its hash: hashing a 25 s flight's 1.2 MB takes about a millisecond,
     * once, as the flight ends (the debrief figures drawn then take far longer). */
    char rel[LOGBOOK_PATH_MAX], hash[17] = "", stored[LOGBOOK_PATH_MAX];
    logbook_error err;
    int rc = 0;
    /* A flight that ended with a recording cut short (a write that failed: a full disk) says
     * so, with where what it holds is. */
    const int partial = logbook_recording_partial(e->lock.recording);
    const bool complete = json_is_true(json_object_get(summary, "complete"));
    if (logbook_store_recording(lb->path, e->lock.recording, rel, sizeof rel, hash, &err) == 0) {
        snprintf(stored, sizeof stored, "%.900s/%.150s", lb->dir, rel);
        snprintf(e->recording, sizeof e->recording, "%s", stored);
    } else {
        snprintf(msg, msg_size, "%s; the flight's recording stays at %s", err.message,
                 e->lock.recording);
        hash[0] = '\0';
        rc = -1;
    }
    if (rc == 0 && partial == 1 && complete) {
        snprintf(msg, msg_size,
                 "the recording stopped short of the flight's end (a write failed); what it "
                 "holds is kept at %s, the flight in the logbook %s",
                 e->recording, lb->path);
        rc = -1;
    }
    json_object_set_new(summary, "recording", json_string(e->recording));
    if (partial >= 0) json_object_set_new(summary, "recording_partial", json_boolean(partial));
    json_object_set_new(summary, "trainee", json_string(lb->trainee));
    json_object_set_new(summary, "logbook_flight", json_string(e->uid));
    char *text = json_dumps(summary, JSON_COMPACT);
    const logbook_start s = start_of(lb, e);
    const logbook_end end = {.uid = e->uid,
                             .summary_json = text,
                             .recording = hash[0] ? e->recording : NULL,
                             .recording_hash = hash[0] ? hash : NULL,
                             .recording_partial = partial >= 0 ? partial : -1,
                             .debrief = figure ? e->debrief : NULL,
                             .debrief_flare = flare ? e->debrief_flare : NULL};
    if (!text || logbook_writer_finish(lb->w, &s, &end, &e->lock)) {
        logbook_unlock_flight(&e->lock, false);
        snprintf(msg, msg_size,
                 "out of memory: the logbook did not get the flight's end; its "
                 "recording stays at %s",
                 e->recording);
        rc = -1;
    }
    free(text);
    return rc;
}

bool fly_logbook_take_error(fly_logbook *lb, char *msg, size_t msg_size)
{
    logbook_error err;
    if (!logbook_writer_take_error(lb->w, &err)) return false;
    snprintf(msg, msg_size, "%s", err.message);
    return true;
}

int fly_logbook_close(fly_logbook *lb, char *msg, size_t msg_size)
{
    if (!lb) return 0;
    logbook_error err;
    const int rc = logbook_writer_stop(lb->w, &err);
    if (rc) snprintf(msg, msg_size, "%s", err.message);
    free(lb);
    return rc;
}

int logbook_copy(const char *from, const char *to, char *msg, size_t msg_size)
{
    logbook_error err;
    if (logbook_copy_file(from, to, &err) == 0) return 0;
    snprintf(msg, msg_size, "%s", err.message);
    return -1;
}
