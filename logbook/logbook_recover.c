/* logbook_recover.c: the flying flights' locks, and the recovery of the flights of processes
 * that died flying them (logbook.h, "Durability").
 *
 * A window that starts a flight first writes recordings/flying-UID.lock (the flight's start as
 * JSON) and holds an exclusive flock on it, then streams recordings/flying-UID.csv and has the
 * row inserted; at the end the recording is stored by hash, the row completed, and only then
 * the lock file and the streamed file removed and the lock released. Whoever opens the logbook
 * later and can take a lock nobody holds knows its process is gone: the flight is marked
 * interrupted (its row inserted from the lock file if it never got in), its partial recording
 * stored by hash. A flying row without a lock file (the lock file is removed only after the row
 * is complete) is of a dead process too.
 */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE /* flock */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <jansson.h>

#include "logbook/logbook_internal.h"

static bool has_end_line(const char *path);

static void set_str(json_t *o, const char *key, const char *v)
{
    if (v) json_object_set_new(o, key, json_string(v));
}

int logbook_lock_flight(const char *logbook_file, const logbook_start *s, logbook_lock *out,
                        logbook_error *err)
{
    out->fd = -1;
    char dir[LOGBOOK_PATH_MAX], base[LOGBOOK_TEXT_MAX], rec_dir[LOGBOOK_PATH_MAX];
    lb_split_path(logbook_file, dir, sizeof dir, base, sizeof base, rec_dir, sizeof rec_dir);
    if (lb_mkdirs(rec_dir))
        return lb_fail(err, LOGBOOK_IO, "cannot create the recordings folder '%s': %s", rec_dir,
                       strerror(errno));
    lb_snprintf(out->lock_path, sizeof out->lock_path, "%s/flying-%s.lock", rec_dir, s->uid);
    lb_snprintf(out->recording, sizeof out->recording, "%s/flying-%s.csv", rec_dir, s->uid);
    const int fd = open(out->lock_path, O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0)
        return lb_fail(err, LOGBOOK_IO, "cannot create the flight's lock '%s': %s", out->lock_path,
                       strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int e = errno;
        close(fd);
        unlink(out->lock_path);
        return lb_fail(err, LOGBOOK_IO, "cannot lock '%s': %s", out->lock_path, strerror(e));
    }
    json_t *o = json_object();
    set_str(o, "logbook", base);
    set_str(o, "uid", s->uid);
    char now[32];
    logbook_now_utc(now, sizeof now);
    set_str(o, "started_utc", s->started_utc ? s->started_utc : now);
    set_str(o, "trainee", s->trainee);
    set_str(o, "lesson", s->lesson);
    set_str(o, "scenario", s->scenario);
    set_str(o, "scenario_name", s->scenario_name);
    set_str(o, "scenario_hash", s->scenario_hash);
    set_str(o, "helicopter", s->helicopter);
    set_str(o, "helicopter_hash", s->helicopter_hash);
    set_str(o, "autorot_version", s->autorot_version);
    set_str(o, "input_device", s->input_device);
    set_str(o, "failure_mode", s->failure_mode);
    char *text = json_dumps(o, JSON_COMPACT);
    json_decref(o);
    const size_t n = text ? strlen(text) : 0;
    const bool ok = text && write(fd, text, n) == (ssize_t)n && write(fd, "\n", 1) == 1;
    const int e = errno;
    free(text);
    if (!ok) {
        unlink(out->lock_path);
        close(fd);
        return lb_fail(err, LOGBOOK_IO, "cannot write the flight's lock '%s': %s", out->lock_path,
                       strerror(e));
    }
    out->fd = fd;
    return 0;
}

void logbook_unlock_flight(logbook_lock *l, bool remove_recording)
{
    if (l->fd < 0) return;
    /* Removed while still held, so that nobody finds an unheld lock of a finished flight. */
    if (remove_recording) unlink(l->recording);
    unlink(l->lock_path);
    close(l->fd);
    l->fd = -1;
}

int logbook_recording_partial(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    fclose(f);
    return !has_end_line(path);
}

/* The recording ends with its "# end N steps" line (it is complete). */
static bool has_end_line(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return false;
    char tail[128] = "";
    if (fseek(f, -(long)(sizeof tail - 1), SEEK_END) != 0) fseek(f, 0, SEEK_SET);
    const size_t n = fread(tail, 1, sizeof tail - 1, f);
    fclose(f);
    tail[n] = '\0';
    return strstr(tail, "\n# end ") != NULL;
}

/* The start of a flight as its lock file says (strings point into j). */
static void start_of(json_t *j, logbook_start *s)
{
    memset(s, 0, sizeof *s);
#define S_(k) s->k = json_string_value(json_object_get(j, #k))
    S_(uid);
    S_(started_utc);
    S_(trainee);
    S_(lesson);
    S_(scenario);
    S_(scenario_name);
    S_(scenario_hash);
    S_(helicopter);
    S_(helicopter_hash);
    S_(autorot_version);
    S_(input_device);
    S_(failure_mode);
#undef S_
}

/* Marks one flight interrupted (inserting it from s when its row never got in). */
static int recover_one(logbook *lb, const char *uid, logbook_start *s, logbook_error *err)
{
    char partial[LOGBOOK_PATH_MAX + 80], partial_rel[LOGBOOK_PATH_MAX + 80];
    lb_snprintf(partial, sizeof partial, "%s/flying-%s.csv", lb->rec_dir, uid);
    lb_snprintf(partial_rel, sizeof partial_rel, "recordings/flying-%s.csv", uid);
    if (lb_begin(lb, err)) return -1;
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, "SELECT id, state FROM flights WHERE uid = ?1", -1, &st, NULL) !=
        SQLITE_OK) {
        lb_rollback(lb);
        return lb_fail_db(lb, err, "recovering a flight");
    }
    lb_bind_text(st, 1, uid);
    int rc = sqlite3_step(st);
    long long id = rc == SQLITE_ROW ? sqlite3_column_int64(st, 0) : -1;
    char state[16] = "";
    if (rc == SQLITE_ROW) lb_col_text(st, 1, state, sizeof state);
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) {
        lb_rollback(lb);
        return lb_fail_db(lb, err, "recovering a flight");
    }
    if (id < 0 && s && s->trainee && s->scenario) {
        s->recording = partial_rel;
        if (lb_write_flight(lb, s, NULL, 1, err)) {
            lb_rollback(lb);
            return -1;
        }
        lb_snprintf(state, sizeof state, "flying");
    }
    bool stored = false;
    if (!strcmp(state, "flying")) {
        char rel[LOGBOOK_PATH_MAX], hash[17] = "", ended[32];
        struct stat fst;
        const bool have = stat(partial, &fst) == 0;
        if (have) {
            struct tm tm;
            gmtime_r(&fst.st_mtime, &tm);
            strftime(ended, sizeof ended, "%Y-%m-%dT%H:%M:%SZ", &tm);
        } else {
            logbook_now_utc(ended, sizeof ended);
        }
        logbook_error serr;
        stored =
            have && logbook_store_recording(lb->path, partial, rel, sizeof rel, hash, &serr) == 0;
        if (sqlite3_prepare_v2(lb->db,
                               "UPDATE flights SET state = 'interrupted', ended_utc = ?1, "
                               "recording = coalesce(?2, recording), recording_hash = ?3, "
                               "recording_partial = ?4 WHERE uid = ?5",
                               -1, &st, NULL) != SQLITE_OK) {
            lb_rollback(lb);
            return lb_fail_db(lb, err, "recovering a flight");
        }
        lb_bind_text(st, 1, ended);
        lb_bind_text(st, 2, stored ? rel : NULL);
        lb_bind_text(st, 3, stored ? hash : NULL);
        if (have)
            sqlite3_bind_int(st, 4, !has_end_line(partial));
        else
            sqlite3_bind_null(st, 4);
        lb_bind_text(st, 5, uid);
        rc = sqlite3_step(st);
        sqlite3_finalize(st);
        if (rc != SQLITE_DONE || lb_commit(lb, err)) {
            if (rc != SQLITE_DONE) lb_fail_db(lb, err, "recovering a flight");
            lb_rollback(lb);
            return -1;
        }
        lb->recovered++;
    } else {
        lb_rollback(lb);
        /* Done (or interrupted) already: the streamed file is a leftover once the row names
         * another recording. */
        stored = true;
        if (sqlite3_prepare_v2(lb->db, "SELECT recording FROM flights WHERE uid = ?1", -1, &st,
                               NULL) == SQLITE_OK) {
            lb_bind_text(st, 1, uid);
            if (sqlite3_step(st) == SQLITE_ROW) {
                char rec[LOGBOOK_PATH_MAX];
                lb_col_text(st, 0, rec, sizeof rec);
                stored = strcmp(rec, partial_rel) != 0;
            }
            sqlite3_finalize(st);
        }
    }
    if (stored) unlink(partial);
    return 0;
}

int lb_recover(logbook *lb, logbook_error *err)
{
    /* 1. The lock files nobody holds. */
    DIR *d = opendir(lb->rec_dir);
    while (d) {
        struct dirent *e = readdir(d);
        if (!e) break;
        const size_t n = strlen(e->d_name);
        if (n < 13 || strncmp(e->d_name, "flying-", 7) || strcmp(e->d_name + n - 5, ".lock"))
            continue;
        char path[LOGBOOK_PATH_MAX + 300];
        lb_snprintf(path, sizeof path, "%s/%s", lb->rec_dir, e->d_name);
        const int fd = open(path, O_RDONLY | O_CLOEXEC);
        if (fd < 0) continue;
        if (flock(fd, LOCK_EX | LOCK_NB) != 0) { /* its window is flying it */
            close(fd);
            continue;
        }
        char text[8192];
        const ssize_t k = read(fd, text, sizeof text - 1);
        text[k > 0 ? k : 0] = '\0';
        json_error_t je;
        json_t *j = json_loads(text, 0, &je);
        const char *owner = json_string_value(json_object_get(j, "logbook"));
        char uid[LOGBOOK_UID_MAX];
        lb_snprintf(uid, sizeof uid, "%.*s", (int)(n - 12), e->d_name + 7);
        int rc = 0;
        /* A lock file without its start is one being written this instant (or a minute-old
         * wreck of a full disk): left alone unless it is old. */
        struct stat fst;
        const bool wreck = !j && fstat(fd, &fst) == 0 && time(NULL) - fst.st_mtime > 60;
        if (wreck || (j && owner && !strcmp(owner, lb->base))) {
            logbook_start s;
            start_of(j, &s);
            rc = recover_one(lb, uid, j ? &s : NULL, err);
            if (rc == 0) unlink(path);
        }
        json_decref(j);
        close(fd);
        if (rc) {
            closedir(d);
            return -1;
        }
    }
    if (d) closedir(d);
    /* 2. Flying rows without a lock file. */
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, "SELECT uid FROM flights WHERE state = 'flying'", -1, &st,
                           NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the flying flights");
    char(*uids)[LOGBOOK_UID_MAX] = NULL;
    int n = 0, rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        char uid[LOGBOOK_UID_MAX], lock[LOGBOOK_PATH_MAX + 80];
        lb_col_text(st, 0, uid, sizeof uid);
        lb_snprintf(lock, sizeof lock, "%s/flying-%s.lock", lb->rec_dir, uid);
        struct stat fst;
        if (stat(lock, &fst) == 0) continue; /* held (step 1 left it) */
        void *w = realloc(uids, (size_t)(n + 1) * sizeof *uids);
        if (!w) break;
        uids = w;
        lb_snprintf(uids[n++], LOGBOOK_UID_MAX, "%s", uid);
    }
    sqlite3_finalize(st);
    int out = 0;
    if (rc != SQLITE_DONE && rc != SQLITE_ROW) out = lb_fail_db(lb, err, "reading the flights");
    for (int i = 0; i < n && out == 0; i++) out = recover_one(lb, uids[i], NULL, err);
    free(uids);
    return out;
}
