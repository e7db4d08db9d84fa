/* logbook.c: the logbook file: open (checks, migration, recovery), the trainees and flights
 * written, and the rows read back (see logbook.h). */
#define _DEFAULT_SOURCE /* realpath */
#include "logbook/logbook.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <pwd.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <jansson.h>

#include "logbook/logbook_internal.h"
#include "sim/files/atomic_file.h"
#include "sim/files/hash.h"

/* The real columns a summary fills: the column (a logbook_flight field of the same name) and
 * the summary's key, a path through nested objects. */
#define LB_REAL_COLUMNS(X)                                                                         \
    X(touchdown_u_kt, "touchdown_u_kt")                                                            \
    X(touchdown_w_fps, "touchdown_w_fps")                                                          \
    X(touchdown_pitch_deg, "touchdown_pitch_deg")                                                  \
    X(touchdown_rotor_rpm, "touchdown_rotor_rpm")                                                  \
    X(touchdown_ellipse, "touchdown_ellipse")                                                      \
    X(e_star_first, "e_star_first")                                                                \
    X(e_star_min, "e_star_min")                                                                    \
    X(optimal_touchdown_ellipse, "optimal_touchdown_ellipse")                                      \
    X(safe_landing_lost_s, "safe_landing_lost.time_since_failure_s")                               \
    X(safe_landing_lost_height_ft, "safe_landing_lost.height_ft")                                  \
    X(safe_landing_lost_speed_kt, "safe_landing_lost.speed_kt")                                    \
    X(flare_start_height_ft, "flare.pilot.collective_flare_start_height_ft")                       \
    X(optimal_flare_start_height_ft, "flare.optimal.collective_flare_start_height_ft")             \
    X(flare_start_difference_ft, "flare.difference.collective_flare_start_height_ft")              \
    X(rotor_min_percent, "rotor_min_percent")                                                      \
    X(entry_delay_s, "entry_delay_s")

typedef struct real_column {
    const char *name, *key;
    size_t offset;
} real_column;

static const real_column real_columns[] = {
#define LB_REAL_ENTRY(name, key) {#name, key, offsetof(logbook_flight, name)},
    LB_REAL_COLUMNS(LB_REAL_ENTRY)
#undef LB_REAL_ENTRY
};
#define N_REAL ((int)(sizeof real_columns / sizeof real_columns[0]))

/* ---- Errors and SQL ------------------------------------------------------------------------ */

int lb_snprintf(char *out, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    const int n = vsnprintf(out, size, fmt, ap);
    va_end(ap);
    return n;
}

int lb_fail(logbook_error *err, logbook_status st, const char *fmt, ...)
{
    if (err) {
        err->status = st;
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->message, sizeof err->message, fmt, ap);
        va_end(ap);
    }
    return -1;
}

logbook_status lb_status_of(int rc)
{
    const int primary = rc & 0xff;
    return primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB ? LOGBOOK_REFUSED : LOGBOOK_IO;
}

int lb_fail_db(logbook *lb, logbook_error *err, const char *what)
{
    const int rc = sqlite3_extended_errcode(lb->db);
    const int primary = rc & 0xff;
    const char *hint = "";
    if (primary == SQLITE_FULL)
        hint = " (the disk or the file-size limit is full)";
    else if (primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN || primary == SQLITE_PERM)
        hint = " (the file or its folder cannot be written)";
    else if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED)
        hint = " (another autorot holds the logbook longer than the busy timeout)";
    else if (primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB)
        hint = " (the file is damaged: it is left as it is)";
    return lb_fail(err, lb_status_of(rc), "%s: %s: %s%s", lb->path, what, sqlite3_errmsg(lb->db),
                   hint);
}

int lb_exec(logbook *lb, const char *sql, logbook_error *err)
{
    char *m = NULL;
    if (sqlite3_exec(lb->db, sql, NULL, NULL, &m) != SQLITE_OK) {
        sqlite3_free(m);
        return lb_fail_db(lb, err, "writing the logbook");
    }
    return 0;
}

int lb_begin(logbook *lb, logbook_error *err)
{
    return lb_exec(lb, "BEGIN IMMEDIATE", err);
}

int lb_commit(logbook *lb, logbook_error *err)
{
    return lb_exec(lb, "COMMIT", err);
}

void lb_rollback(logbook *lb)
{
    if (!sqlite3_get_autocommit(lb->db)) sqlite3_exec(lb->db, "ROLLBACK", NULL, NULL, NULL);
}

int lb_bind_text(sqlite3_stmt *st, int i, const char *s)
{
    return s ? sqlite3_bind_text(st, i, s, -1, SQLITE_TRANSIENT) : sqlite3_bind_null(st, i);
}

int lb_bind_real(sqlite3_stmt *st, int i, double v)
{
    return isfinite(v) ? sqlite3_bind_double(st, i, v) : sqlite3_bind_null(st, i);
}

void lb_col_text(sqlite3_stmt *st, int i, char *out, size_t size)
{
    const unsigned char *t = sqlite3_column_text(st, i);
    lb_snprintf(out, size, "%s", t ? (const char *)t : "");
}

double lb_col_real(sqlite3_stmt *st, int i)
{
    return sqlite3_column_type(st, i) == SQLITE_NULL ? NAN : sqlite3_column_double(st, i);
}

static int col_int_or(sqlite3_stmt *st, int i, int def)
{
    return sqlite3_column_type(st, i) == SQLITE_NULL ? def : sqlite3_column_int(st, i);
}

/* ---- Files --------------------------------------------------------------------------------- */

int lb_mkdirs(const char *path)
{
    char p[LOGBOOK_PATH_MAX];
    lb_snprintf(p, sizeof p, "%s", path);
    for (char *s = p + 1;; s++) {
        if (*s == '/' || !*s) {
            const char c = *s;
            *s = '\0';
            if (mkdir(p, 0777) != 0 && errno != EEXIST) return -1;
            *s = c;
            if (!c) break;
        }
    }
    struct stat st;
    if (stat(p, &st) != 0) return -1;
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return -1;
    }
    return 0;
}

int lb_hash_file(const char *path, char hex[17])
{
    FILE *f = fopen(path, "rb");
    if (!f) return -1;
    uint64_t h = HASH_FNV1A_INIT;
    char buf[1 << 16];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0) h = hash_fnv1a(h, buf, k);
    const int bad = ferror(f);
    fclose(f);
    if (bad) {
        errno = EIO;
        return -1;
    }
    lb_snprintf(hex, 17, "%016llx", (unsigned long long)h);
    return 0;
}

int logbook_hash_file(const char *path, char hex[17])
{
    return lb_hash_file(path, hex);
}

int logbook_copy_file(const char *from, const char *to, logbook_error *err)
{
    return lb_copy_file(from, to, err);
}

int lb_copy_file(const char *from, const char *to, logbook_error *err)
{
    FILE *f = fopen(from, "rb");
    if (!f) return lb_fail(err, LOGBOOK_IO, "cannot read '%s': %s", from, strerror(errno));
    atomic_file out;
    if (atomic_file_open(&out, to)) {
        fclose(f);
        char m[1200];
        return lb_fail(err, LOGBOOK_IO, "%s", atomic_file_message(&out, m, sizeof m));
    }
    char buf[1 << 16];
    size_t k;
    while ((k = fread(buf, 1, sizeof buf, f)) > 0) atomic_file_write(&out, buf, k);
    const int bad = ferror(f);
    fclose(f);
    if (bad) {
        atomic_file_abort(&out);
        return lb_fail(err, LOGBOOK_IO, "cannot read '%s'", from);
    }
    if (atomic_file_commit(&out)) {
        char m[1200];
        return lb_fail(err, LOGBOOK_IO, "%s", atomic_file_message(&out, m, sizeof m));
    }
    return 0;
}

void lb_rel_path(const logbook *lb, const char *path, char *out, size_t size)
{
    const size_t n = strlen(lb->dir);
    if (!strncmp(path, lb->dir, n) && path[n] == '/')
        lb_snprintf(out, size, "%s", path + n + 1);
    else
        lb_snprintf(out, size, "%s", path);
}

void logbook_abs_path(const logbook *lb, const char *rel, char *out, size_t size)
{
    if (!rel[0])
        out[0] = '\0';
    else if (rel[0] == '/')
        lb_snprintf(out, size, "%s", rel);
    else
        lb_snprintf(out, size, "%s/%s", lb->dir, rel);
}

/* Two files with the same bytes (the hash already matched: this rules out a collision). */
static bool same_bytes(const char *a, const char *b)
{
    FILE *fa = fopen(a, "rb"), *fb = fopen(b, "rb");
    bool same = fa && fb;
    char x[1 << 15], y[1 << 15];
    while (same) {
        const size_t na = fread(x, 1, sizeof x, fa), nb = fread(y, 1, sizeof y, fb);
        if (na != nb || memcmp(x, y, na)) same = false;
        if (na == 0) break;
    }
    if (fa) fclose(fa);
    if (fb) fclose(fb);
    return same;
}

void lb_split_path(const char *file, char *dir, size_t dir_size, char *base, size_t base_size,
                   char *rec_dir, size_t rec_size)
{
    const char *slash = strrchr(file, '/');
    if (slash == file)
        lb_snprintf(dir, dir_size, "/");
    else
        lb_snprintf(dir, dir_size, "%.*s", slash ? (int)(slash - file) : 1, slash ? file : ".");
    lb_snprintf(base, base_size, "%s", slash ? slash + 1 : file);
    lb_snprintf(rec_dir, rec_size, "%s/recordings", strcmp(dir, "/") ? dir : "");
}

int logbook_store_recording(const char *logbook_file, const char *path, char *rel, size_t rel_size,
                            char hash[17], logbook_error *err)
{
    char dir[LOGBOOK_PATH_MAX], base[LOGBOOK_TEXT_MAX], rec_dir[LOGBOOK_PATH_MAX];
    lb_split_path(logbook_file, dir, sizeof dir, base, sizeof base, rec_dir, sizeof rec_dir);
    if (lb_hash_file(path, hash))
        return lb_fail(err, LOGBOOK_IO, "cannot read the recording '%s': %s", path,
                       strerror(errno));
    if (lb_mkdirs(rec_dir))
        return lb_fail(err, LOGBOOK_IO, "cannot create '%s': %s", rec_dir, strerror(errno));
    /* HASH.csv, or HASH-2.csv ... in the (never yet seen) case of two recordings of one hash. */
    for (int k = 1; k < 100; k++) {
        char name[64], to[LOGBOOK_PATH_MAX + 64];
        if (k == 1)
            lb_snprintf(name, sizeof name, "%s.csv", hash);
        else
            lb_snprintf(name, sizeof name, "%s-%d.csv", hash, k);
        lb_snprintf(to, sizeof to, "%s/%s", rec_dir, name);
        lb_snprintf(rel, rel_size, "recordings/%s", name);
        struct stat st;
        if (stat(to, &st) == 0) {
            if (same_bytes(path, to)) return 0;
            continue;
        }
        if (link(path, to) == 0) return 0;
        if (errno == EEXIST) {
            if (same_bytes(path, to)) return 0;
            continue;
        }
        return lb_copy_file(path, to, err); /* a file system without hard links */
    }
    return lb_fail(err, LOGBOOK_IO, "%s: a hundred different recordings of hash %s", rec_dir, hash);
}

/* ---- Open ---------------------------------------------------------------------------------- */

void logbook_def_default(logbook_def *d)
{
    memset(d, 0, sizeof *d);
    d->create = true;
    d->recover = true;
    d->busy_timeout_ms = 10000;
}

int logbook_default_path(char *out, size_t size, logbook_error *err)
{
    const char *xdg = getenv("XDG_DATA_HOME"), *home = getenv("HOME");
    if (xdg && xdg[0] == '/')
        lb_snprintf(out, size, "%s/autorot/logbook.sqlite", xdg);
    else if (home && home[0])
        lb_snprintf(out, size, "%s/.local/share/autorot/logbook.sqlite", home);
    else
        return lb_fail(err, LOGBOOK_IO,
                       "no logbook: neither XDG_DATA_HOME nor HOME is set (give --logbook FILE)");
    return 0;
}

/* "is not an autorot logbook" unless the file is SQLite's (its 16-byte header) or empty. */
static int check_header(const char *path, logbook_error *err)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return lb_fail(err, LOGBOOK_IO, "cannot read the logbook '%s': %s", path, strerror(errno));
    char h[16];
    const size_t n = fread(h, 1, sizeof h, f);
    fclose(f);
    if (n == 0) return 0;
    if (n < 16 || memcmp(h, "SQLite format 3", 16) != 0)
        return lb_fail(err, LOGBOOK_REFUSED,
                       "'%s' is not an autorot logbook (not a SQLite file: corrupt, or another "
                       "program's): refused, and left as it is",
                       path);
    return 0;
}

static int pragma_int(logbook *lb, const char *sql, int *v)
{
    sqlite3_stmt *st;
    int rc = sqlite3_prepare_v2(lb->db, sql, -1, &st, NULL);
    if (rc != SQLITE_OK) return rc;
    rc = sqlite3_step(st);
    *v = rc == SQLITE_ROW ? sqlite3_column_int(st, 0) : 0;
    sqlite3_finalize(st);
    return rc == SQLITE_ROW ? SQLITE_OK : rc;
}

/* The file's application id and version: ours, new (empty) or refused. */
static int check_identity(logbook *lb, int *version, logbook_error *err)
{
    int app = 0, tables = 0;
    int rc = pragma_int(lb, "PRAGMA application_id", &app);
    if (rc == SQLITE_OK) rc = pragma_int(lb, "PRAGMA user_version", version);
    if (rc == SQLITE_OK) rc = pragma_int(lb, "SELECT count(*) FROM sqlite_master", &tables);
    if (rc != SQLITE_OK) {
        if (lb_status_of(rc) == LOGBOOK_REFUSED)
            return lb_fail(err, LOGBOOK_REFUSED,
                           "'%s' is not an autorot logbook (SQLite says: %s): refused, and left "
                           "as it is",
                           lb->path, sqlite3_errstr(rc));
        return lb_fail_db(lb, err, "reading the logbook");
    }
    if (app == 0 && tables == 0 && *version == 0) return 0; /* new */
    if (app != LOGBOOK_APPLICATION_ID)
        return lb_fail(err, LOGBOOK_REFUSED,
                       "'%s' is not an autorot logbook (a SQLite file of another program: "
                       "application_id %d, %d tables): refused, and left as it is",
                       lb->path, app, tables);
    if (*version > LOGBOOK_SCHEMA_VERSION)
        return lb_fail(err, LOGBOOK_REFUSED,
                       "'%s' has logbook schema version %d, newer than this autorot knows (%d): "
                       "refused (a newer autorot wrote it; it is not migrated down)",
                       lb->path, *version, LOGBOOK_SCHEMA_VERSION);
    if (*version < 1)
        return lb_fail(err, LOGBOOK_REFUSED,
                       "'%s' is marked as an autorot logbook but has no schema version: refused",
                       lb->path);
    return 0;
}

/* PRAGMA journal_mode = WAL: it needs a moment alone with the file, so it is tried again while
 * another process holds it. */
static int set_wal(logbook *lb, logbook_error *err)
{
    for (int attempt = 0; attempt < 200; attempt++) {
        sqlite3_stmt *st;
        int rc = sqlite3_prepare_v2(lb->db, "PRAGMA journal_mode = WAL", -1, &st, NULL);
        if (rc == SQLITE_OK) {
            rc = sqlite3_step(st);
            const unsigned char *mode = rc == SQLITE_ROW ? sqlite3_column_text(st, 0) : NULL;
            const bool wal = mode && !strcmp((const char *)mode, "wal");
            sqlite3_finalize(st);
            if (wal) return 0;
            if (rc == SQLITE_ROW)
                return lb_fail(err, LOGBOOK_IO,
                               "%s: cannot use the write-ahead log (journal mode %s)", lb->path,
                               mode ? (const char *)mode : "?");
        }
        if ((rc & 0xff) != SQLITE_BUSY && (rc & 0xff) != SQLITE_LOCKED)
            return lb_fail_db(lb, err, "setting the write-ahead log");
        const struct timespec ts = {0, 10 * 1000 * 1000};
        nanosleep(&ts, NULL);
    }
    return lb_fail_db(lb, err, "setting the write-ahead log");
}

logbook *logbook_open(const logbook_def *d, logbook_error *err)
{
    if (err) err->status = LOGBOOK_OK, err->message[0] = '\0';
    if (!d->path || !d->path[0]) {
        lb_fail(err, LOGBOOK_BAD_VALUE, "no logbook file given");
        return NULL;
    }
    logbook *lb = calloc(1, sizeof *lb);
    if (!lb) {
        lb_fail(err, LOGBOOK_IO, "out of memory");
        return NULL;
    }
    /* The folder as an absolute path, so that stored paths are relative to something fixed. */
    char given[LOGBOOK_PATH_MAX];
    lb_snprintf(given, sizeof given, "%s", d->path);
    const char *slash = strrchr(given, '/');
    char dir[LOGBOOK_PATH_MAX];
    if (slash == given)
        lb_snprintf(dir, sizeof dir, "/");
    else
        lb_snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - given) : 1, slash ? given : ".");
    lb_snprintf(lb->base, sizeof lb->base, "%s", slash ? slash + 1 : given);
    struct stat st;
    const bool exists = stat(given, &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) {
        lb_fail(err, LOGBOOK_REFUSED,
                "'%s' is a directory: the logbook is one file (e.g. %s/logbook.sqlite); the "
                "flights of a directory logbook come in with `autorot logbook import %s`",
                given, given, given);
        goto fail;
    }
    if (exists && !S_ISREG(st.st_mode)) {
        lb_fail(err, LOGBOOK_REFUSED, "'%s' is not a regular file: refused", given);
        goto fail;
    }
    if (!exists) {
        if (errno != ENOENT) {
            lb_fail(err, LOGBOOK_IO, "cannot reach the logbook '%s': %s", given, strerror(errno));
            goto fail;
        }
        if (!d->create) {
            lb_fail(err, LOGBOOK_NOT_FOUND, "no logbook at '%s' (autorot fly starts one)", given);
            goto fail;
        }
        if (lb_mkdirs(dir)) {
            lb_fail(err, LOGBOOK_IO, "cannot create the logbook's folder '%s': %s", dir,
                    strerror(errno));
            goto fail;
        }
    } else if (check_header(given, err)) {
        goto fail;
    }
    char real[PATH_MAX];
    if (!realpath(dir, real)) {
        lb_fail(err, LOGBOOK_IO, "cannot reach the logbook's folder '%s': %s", dir,
                strerror(errno));
        goto fail;
    }
    lb_snprintf(lb->dir, sizeof lb->dir, "%s", real);
    lb_snprintf(lb->path, sizeof lb->path, "%s%s%s", lb->dir, strcmp(lb->dir, "/") ? "/" : "",
                lb->base);
    lb_snprintf(lb->rec_dir, sizeof lb->rec_dir, "%s/recordings", lb->dir);
    lb_snprintf(lb->fig_dir, sizeof lb->fig_dir, "%s/figures", lb->dir);
    const int flags =
        SQLITE_OPEN_READWRITE | (d->create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_NOFOLLOW;
    const int rc = sqlite3_open_v2(lb->path, &lb->db, flags, NULL);
    if (rc != SQLITE_OK) {
        if (!lb->db) {
            lb_fail(err, LOGBOOK_IO, "%s: cannot open: out of memory", lb->path);
            goto fail;
        }
        lb_fail_db(lb, err, "cannot open the logbook");
        goto fail;
    }
    sqlite3_extended_result_codes(lb->db, 1);
    sqlite3_busy_timeout(lb->db, d->busy_timeout_ms > 0 ? d->busy_timeout_ms : 10000);
    int version = 0;
    if (check_identity(lb, &version, err)) goto fail;
    lb->opened_version = version;
    if (set_wal(lb, err) || lb_exec(lb, "PRAGMA synchronous = FULL", err) ||
        lb_exec(lb, "PRAGMA foreign_keys = ON", err))
        goto fail;
    if (version < LOGBOOK_SCHEMA_VERSION && lb_schema_upgrade(lb, version, err)) goto fail;
    if (d->recover && lb_recover(lb, err)) goto fail;
    return lb;
fail:
    logbook_close(lb);
    return NULL;
}

void logbook_close(logbook *lb)
{
    if (!lb) return;
    if (lb->db) sqlite3_close_v2(lb->db);
    free(lb);
}

const char *logbook_path(const logbook *lb)
{
    return lb->path;
}

const char *logbook_dir(const logbook *lb)
{
    return lb->dir;
}

int logbook_opened_version(const logbook *lb)
{
    return lb->opened_version;
}

int logbook_recovered(const logbook *lb)
{
    return lb->recovered;
}

int logbook_check_writable(logbook *lb, logbook_error *err)
{
    if (lb_begin(lb, err)) return -1;
    return lb_commit(lb, err);
}

/* ---- Time and names ------------------------------------------------------------------------ */

void logbook_now_utc(char *out, size_t size)
{
    const time_t now = time(NULL);
    struct tm tm;
    gmtime_r(&now, &tm);
    strftime(out, size, "%Y-%m-%dT%H:%M:%SZ", &tm);
}

void logbook_new_uid(char *out, size_t size)
{
    /* Unique within a process by the counter's atomic increment, across processes by the pid,
     * across reboots by the time. */
    static _Atomic unsigned counter; /* the one exception to "no mutable globals": a counter */
    const unsigned k = ++counter;
    const time_t now = time(NULL);
    struct tm tm;
    gmtime_r(&now, &tm);
    char stamp[32];
    strftime(stamp, sizeof stamp, "%Y%m%dT%H%M%SZ", &tm);
    lb_snprintf(out, size, "%s-%ld-%u", stamp, (long)getpid(), k);
}

int logbook_trainee_name_check(const char *name, logbook_error *err)
{
    const size_t n = name ? strlen(name) : 0;
    if (n == 0 || n > 100)
        return lb_fail(err, LOGBOOK_BAD_VALUE, "a trainee's name is 1 to 100 bytes (this is %zu)",
                       n);
    bool visible = false;
    for (size_t i = 0; i < n; i++) {
        const unsigned char c = (unsigned char)name[i];
        if (c < 0x20 || c == 0x7f)
            return lb_fail(err, LOGBOOK_BAD_VALUE,
                           "a trainee's name has no control characters (byte %zu is 0x%02x)", i, c);
        if (c != ' ') visible = true;
    }
    if (!visible) return lb_fail(err, LOGBOOK_BAD_VALUE, "a trainee's name is not all blanks");
    return 0;
}

int lb_trainee_id(logbook *lb, const char *name, bool touch, long long *id, logbook_error *err)
{
    char now[32];
    logbook_now_utc(now, sizeof now);
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db,
                           "INSERT INTO trainees (name, created_utc, last_used_utc) "
                           "VALUES (?1, ?2, ?2) ON CONFLICT(name) DO NOTHING",
                           -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "writing the trainee");
    lb_bind_text(st, 1, name);
    lb_bind_text(st, 2, now);
    int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) return lb_fail_db(lb, err, "writing the trainee");
    if (touch) {
        if (sqlite3_prepare_v2(lb->db, "UPDATE trainees SET last_used_utc = ?2 WHERE name = ?1", -1,
                               &st, NULL) != SQLITE_OK)
            return lb_fail_db(lb, err, "writing the trainee");
        lb_bind_text(st, 1, name);
        lb_bind_text(st, 2, now);
        rc = sqlite3_step(st);
        sqlite3_finalize(st);
        if (rc != SQLITE_DONE) return lb_fail_db(lb, err, "writing the trainee");
    }
    if (sqlite3_prepare_v2(lb->db, "SELECT id FROM trainees WHERE name = ?1", -1, &st, NULL) !=
        SQLITE_OK)
        return lb_fail_db(lb, err, "reading the trainee");
    lb_bind_text(st, 1, name);
    rc = sqlite3_step(st);
    *id = rc == SQLITE_ROW ? sqlite3_column_int64(st, 0) : -1;
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW) return lb_fail_db(lb, err, "reading the trainee");
    return 0;
}

int logbook_last_trainee(logbook *lb, char *out, size_t size, logbook_error *err)
{
    out[0] = '\0';
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db,
                           "SELECT name FROM trainees ORDER BY last_used_utc DESC, id DESC "
                           "LIMIT 1",
                           -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the trainees");
    const int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) lb_col_text(st, 0, out, size);
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) return lb_fail_db(lb, err, "reading the trainees");
    return 0;
}

int logbook_default_trainee(logbook *lb, char *out, size_t size, logbook_error *err)
{
    if (logbook_last_trainee(lb, out, size, err)) return -1;
    if (out[0]) return 0;
    const struct passwd *pw = getpwuid(geteuid());
    const char *n = pw && pw->pw_name && pw->pw_name[0] ? pw->pw_name : getenv("LOGNAME");
    if (!n || !n[0]) n = getenv("USER");
    lb_snprintf(out, size, "%s", n && n[0] ? n : "trainee");
    return 0;
}

int logbook_set_figures(logbook *lb, long long id, const char *debrief, const char *debrief_flare,
                        logbook_error *err)
{
    char a[LOGBOOK_PATH_MAX] = "", b[LOGBOOK_PATH_MAX] = "";
    if (debrief) lb_rel_path(lb, debrief, a, sizeof a);
    if (debrief_flare) lb_rel_path(lb, debrief_flare, b, sizeof b);
    sqlite3_stmt *st;
    if (lb_begin(lb, err)) return -1;
    if (sqlite3_prepare_v2(lb->db,
                           "UPDATE flights SET debrief = ?1, debrief_flare = ?2 WHERE id = ?3", -1,
                           &st, NULL) != SQLITE_OK) {
        lb_fail_db(lb, err, "writing the flight");
        lb_rollback(lb);
        return -1;
    }
    lb_bind_text(st, 1, a[0] ? a : NULL);
    lb_bind_text(st, 2, b[0] ? b : NULL);
    sqlite3_bind_int64(st, 3, id);
    const int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE || lb_commit(lb, err)) {
        if (rc != SQLITE_DONE) lb_fail_db(lb, err, "writing the flight");
        lb_rollback(lb);
        return -1;
    }
    return 0;
}

int logbook_use_trainee(logbook *lb, const char *name, logbook_error *err)
{
    if (logbook_trainee_name_check(name, err)) return -1;
    long long id;
    if (lb_begin(lb, err)) return -1;
    if (lb_trainee_id(lb, name, true, &id, err) || lb_commit(lb, err)) {
        lb_rollback(lb);
        return -1;
    }
    return 0;
}

/* ---- Measures ------------------------------------------------------------------------------ */

/* Each key measure's name, its column (the summary's key), its label, and the lesson grader's
 * measure of that kind (docs/lessons.md "The measures": a standard of it is the measure's band
 * in the progress). */
static const struct {
    const char *name, *key, *label, *grader;
} measures[LOGBOOK_MEASURES] = {
    {"entry delay", "entry_delay_s", "Entry delay (s)", "entry_delay_s"},
    {"rotor minimum", "rotor_min_percent", "Rotor minimum (%)", "rotor_min_percent"},
    {"flare start against the optimum", "flare_start_difference_ft",
     "Flare start minus optimum's (ft)", "collective_pull_vs_optimal_ft"},
    {"touchdown rate of descent", "touchdown_w_fps", "Touchdown descent (ft/s)",
     "touchdown_sink_fps"},
};

const char *logbook_measure_name(logbook_measure m)
{
    return measures[m].name;
}

const char *logbook_measure_key(logbook_measure m)
{
    return measures[m].key;
}

const char *logbook_measure_label(logbook_measure m)
{
    return measures[m].label;
}

/* Case-insensitive substring. */
static bool has(const char *hay, const char *needle)
{
    const size_t n = strlen(needle);
    for (const char *p = hay; *p; p++) {
        size_t i = 0;
        while (i < n && p[i] && (p[i] | 0x20) == (needle[i] | 0x20)) i++;
        if (i == n) return true;
    }
    return false;
}

const char *logbook_measure_grader(logbook_measure m)
{
    return measures[m].grader;
}

int logbook_measure_of(const char *measure, const char *standard)
{
    /* The lesson grader's measures by name; another grader's by the words of its measure, and
     * only a standard that names no measure by the words of its name (a lesson's "rotor in the
     * entry" measures the rotor, not the entry delay). */
    for (int m = 0; measure && m < LOGBOOK_MEASURES; m++)
        if (!strcmp(measure, measures[m].grader)) return m;
    const char *s = measure && measure[0] ? measure : standard;
    if (!s || !s[0]) return -1;
    if (has(s, "entry") && !has(s, "rotor")) return LOGBOOK_ENTRY_DELAY;
    if (has(s, "rotor") && (has(s, "min") || has(s, "low"))) return LOGBOOK_ROTOR_MIN;
    if (has(s, "flare") && (has(s, "start") || has(s, "height")) && !has(s, "cyclic"))
        return LOGBOOK_FLARE_START;
    if (has(s, "touchdown") &&
        (has(s, "descent") || has(s, "sink") || has(s, "rod") || has(s, "vertical")))
        return LOGBOOK_TOUCHDOWN_DESCENT;
    return -1;
}

/* ---- Writing a flight ---------------------------------------------------------------------- */

/* The value at a dotted path of nested objects, or NULL. */
static json_t *at_path(json_t *o, const char *path)
{
    char key[128];
    while (o && *path) {
        const char *dot = strchr(path, '.');
        const size_t n = dot ? (size_t)(dot - path) : strlen(path);
        lb_snprintf(key, sizeof key, "%.*s", (int)n, path);
        o = json_is_object(o) ? json_object_get(o, key) : NULL;
        path += n + (dot ? 1 : 0);
    }
    return o;
}

static const char *str_at(json_t *o, const char *path)
{
    return json_string_value(at_path(o, path));
}

static double num_at(json_t *o, const char *path)
{
    const json_t *v = at_path(o, path);
    return json_is_number(v) ? json_number_value(v) : NAN;
}

/* A grade as text (a number printed shortest) and as a number where it is one. */
static void grade_of(const json_t *g, char *text, size_t size, double *value)
{
    text[0] = '\0';
    *value = NAN;
    if (json_is_number(g)) {
        *value = json_number_value(g);
        lb_snprintf(text, size, "%.15g", *value);
    } else if (json_is_string(g)) {
        const char *s = json_string_value(g);
        lb_snprintf(text, size, "%s", s);
        char *end;
        const double v = strtod(s, &end);
        if (end != s && !*end && isfinite(v)) *value = v;
    }
}

/* The grades of the summary's lesson object (replacing any the flight had). */
static int write_grades(logbook *lb, long long flight_id, json_t *standards, double *entry_delay,
                        logbook_error *err)
{
    sqlite3_stmt *del, *ins;
    if (sqlite3_prepare_v2(lb->db, "DELETE FROM grades WHERE flight_id = ?1", -1, &del, NULL) !=
        SQLITE_OK)
        return lb_fail_db(lb, err, "writing the grades");
    sqlite3_bind_int64(del, 1, flight_id);
    int rc = sqlite3_step(del);
    sqlite3_finalize(del);
    if (rc != SQLITE_DONE) return lb_fail_db(lb, err, "writing the grades");
    if (!json_is_array(standards)) return 0;
    if (sqlite3_prepare_v2(lb->db,
                           "INSERT INTO grades (flight_id, ordinal, standard, measure, measured, "
                           "tolerance, unit, met, low, high, key_measure) "
                           "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
                           -1, &ins, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "writing the grades");
    size_t i;
    json_t *s;
    int ordinal = 0;
    json_array_foreach(standards, i, s)
    {
        if (!json_is_object(s)) continue;
        const char *name = str_at(s, "name");
        const char *measure = str_at(s, "measure");
        char tol[LOGBOOK_TEXT_MAX] = "";
        const json_t *t = json_object_get(s, "tolerance");
        if (t) {
            char *dump = json_dumps(t, JSON_ENCODE_ANY | JSON_COMPACT);
            if (dump) lb_snprintf(tol, sizeof tol, "%s", dump);
            free(dump);
        }
        double lo, hi;
        lb_tolerance_band(tol, &lo, &hi);
        const int key = logbook_measure_of(measure, name);
        const double measured = num_at(s, "measured");
        if (key == LOGBOOK_ENTRY_DELAY && isnan(*entry_delay)) *entry_delay = measured;
        sqlite3_reset(ins);
        sqlite3_bind_int64(ins, 1, flight_id);
        sqlite3_bind_int(ins, 2, ++ordinal);
        lb_bind_text(ins, 3, name ? name : "(unnamed)");
        lb_bind_text(ins, 4, measure);
        lb_bind_real(ins, 5, measured);
        lb_bind_text(ins, 6, tol[0] ? tol : NULL);
        lb_bind_text(ins, 7, str_at(s, "unit"));
        sqlite3_bind_int(ins, 8, json_is_true(json_object_get(s, "met")));
        lb_bind_real(ins, 9, lo);
        lb_bind_real(ins, 10, hi);
        if (key >= 0)
            sqlite3_bind_int(ins, 11, key);
        else
            sqlite3_bind_null(ins, 11);
        if (sqlite3_step(ins) != SQLITE_DONE) {
            sqlite3_finalize(ins);
            return lb_fail_db(lb, err, "writing the grades");
        }
    }
    sqlite3_finalize(ins);
    return 0;
}

static int insert_flight(logbook *lb, const logbook_start *s, logbook_error *err)
{
    if (logbook_trainee_name_check(s->trainee, err)) return -1;
    long long tid;
    if (lb_trainee_id(lb, s->trainee, true, &tid, err)) return -1;
    char now[32], rec[LOGBOOK_PATH_MAX];
    logbook_now_utc(now, sizeof now);
    lb_rel_path(lb, s->recording ? s->recording : "", rec, sizeof rec);
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db,
                           "INSERT INTO flights (uid, state, started_utc, trainee_id, lesson, "
                           "scenario, scenario_name, scenario_hash, helicopter, helicopter_hash, "
                           "autorot_version, input_device, failure_mode, recording) VALUES "
                           "(?1, 'flying', ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13)",
                           -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "writing the flight");
    lb_bind_text(st, 1, s->uid);
    lb_bind_text(st, 2, s->started_utc ? s->started_utc : now);
    sqlite3_bind_int64(st, 3, tid);
    lb_bind_text(st, 4, s->lesson && s->lesson[0] ? s->lesson : NULL);
    lb_bind_text(st, 5, s->scenario ? s->scenario : "");
    lb_bind_text(st, 6, s->scenario_name);
    lb_bind_text(st, 7, s->scenario_hash);
    lb_bind_text(st, 8, s->helicopter);
    lb_bind_text(st, 9, s->helicopter_hash);
    lb_bind_text(st, 10, s->autorot_version);
    lb_bind_text(st, 11, s->input_device);
    lb_bind_text(st, 12, s->failure_mode);
    lb_bind_text(st, 13, rec);
    const int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) return lb_fail_db(lb, err, "writing the flight");
    return 0;
}

/* The row's id for uid, or -1 (none). */
static int flight_id_of(logbook *lb, const char *uid, long long *id, logbook_error *err)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, "SELECT id FROM flights WHERE uid = ?1", -1, &st, NULL) !=
        SQLITE_OK)
        return lb_fail_db(lb, err, "reading the flight");
    lb_bind_text(st, 1, uid);
    const int rc = sqlite3_step(st);
    *id = rc == SQLITE_ROW ? sqlite3_column_int64(st, 0) : -1;
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) return lb_fail_db(lb, err, "reading the flight");
    return 0;
}

static int update_flight(logbook *lb, long long id, const logbook_end *e, logbook_error *err)
{
    json_t *sum = NULL;
    if (e->summary_json) {
        json_error_t je;
        sum = json_loads(e->summary_json, 0, &je);
        if (!json_is_object(sum)) {
            json_decref(sum);
            return lb_fail(err, LOGBOOK_BAD_VALUE, "the flight's summary is not a JSON object: %s",
                           je.text);
        }
    }
    double v[N_REAL];
    for (int i = 0; i < N_REAL; i++) v[i] = num_at(sum, real_columns[i].key);
    json_t *lesson = at_path(sum, "lesson");
    char grade[32] = "";
    double grade_value = NAN;
    int passed = -1;
    if (json_is_object(lesson)) {
        grade_of(json_object_get(lesson, "grade"), grade, sizeof grade, &grade_value);
        const json_t *p = json_object_get(lesson, "passed");
        if (json_is_boolean(p)) passed = json_is_true(p);
    }
    int partial = e->recording_partial;
    if (partial < 0) {
        const json_t *c = at_path(sum, "complete");
        partial = json_is_boolean(c) ? !json_is_true(c) : -1;
    }
    char now[32], rec[LOGBOOK_PATH_MAX] = "", db[LOGBOOK_PATH_MAX] = "", dbf[LOGBOOK_PATH_MAX] = "";
    logbook_now_utc(now, sizeof now);
    if (e->recording) lb_rel_path(lb, e->recording, rec, sizeof rec);
    if (e->debrief) lb_rel_path(lb, e->debrief, db, sizeof db);
    if (e->debrief_flare) lb_rel_path(lb, e->debrief_flare, dbf, sizeof dbf);
    /* The grades first: the entry delay may come from one. */
    double *entry = &v[N_REAL - 1];
    if (sum && write_grades(lb, id, json_object_get(lesson, "standards"), entry, err)) {
        json_decref(sum);
        return -1;
    }
    char sql[2400];
    int k =
        lb_snprintf(sql, sizeof sql,
                    "UPDATE flights SET state = ?1, ended_utc = ?2, verdict = ?3, reason = ?4, "
                    "input_device = coalesce(?5, input_device), failure_mode = coalesce(?6, "
                    "failure_mode), lesson = coalesce(lesson, ?7), grade = ?8, grade_value = ?9, "
                    "passed = ?10, recording = coalesce(?11, recording), recording_hash = "
                    "coalesce(?12, recording_hash), recording_partial = ?13, debrief = ?14, "
                    "debrief_flare = ?15");
    for (int i = 0; i < N_REAL; i++)
        k += lb_snprintf(sql + k, sizeof sql - (size_t)k, ", %s = ?%d", real_columns[i].name,
                         20 + i);
    lb_snprintf(sql + k, sizeof sql - (size_t)k, " WHERE id = ?19");
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, sql, -1, &st, NULL) != SQLITE_OK) {
        json_decref(sum);
        return lb_fail_db(lb, err, "writing the flight");
    }
    const char *lesson_name = str_at(lesson, "lesson");
    if (!lesson_name) lesson_name = str_at(lesson, "name");
    lb_bind_text(st, 1, e->state ? e->state : "done");
    lb_bind_text(st, 2, e->ended_utc ? e->ended_utc : now);
    lb_bind_text(st, 3, str_at(sum, "verdict"));
    lb_bind_text(st, 4, str_at(sum, "reason"));
    lb_bind_text(st, 5, str_at(sum, "input_device"));
    lb_bind_text(st, 6, str_at(sum, "failure"));
    lb_bind_text(st, 7, lesson_name);
    lb_bind_text(st, 8, grade[0] ? grade : NULL);
    lb_bind_real(st, 9, grade_value);
    if (passed >= 0)
        sqlite3_bind_int(st, 10, passed);
    else
        sqlite3_bind_null(st, 10);
    lb_bind_text(st, 11, rec[0] ? rec : NULL);
    lb_bind_text(st, 12, e->recording_hash);
    if (partial >= 0)
        sqlite3_bind_int(st, 13, partial);
    else
        sqlite3_bind_null(st, 13);
    lb_bind_text(st, 14, db[0] ? db : NULL);
    lb_bind_text(st, 15, dbf[0] ? dbf : NULL);
    sqlite3_bind_int64(st, 19, id);
    for (int i = 0; i < N_REAL; i++) lb_bind_real(st, 20 + i, v[i]);
    int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    json_decref(sum);
    if (rc != SQLITE_DONE) return lb_fail_db(lb, err, "writing the flight");
    if (!e->summary_json) return 0;
    if (sqlite3_prepare_v2(lb->db,
                           "INSERT INTO summaries (flight_id, json) VALUES (?1, ?2) "
                           "ON CONFLICT(flight_id) DO UPDATE SET json = excluded.json",
                           -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "writing the flight's summary");
    sqlite3_bind_int64(st, 1, id);
    lb_bind_text(st, 2, e->summary_json);
    rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) return lb_fail_db(lb, err, "writing the flight's summary");
    return 0;
}

int lb_write_flight(logbook *lb, const logbook_start *s, const logbook_end *e, int mode,
                    logbook_error *err)
{
    long long id = -1;
    const char *uid = e ? e->uid : s->uid;
    if (mode != 1 && flight_id_of(lb, uid, &id, err)) return -1;
    if (id < 0) {
        if (mode == 0 || !s)
            return lb_fail(err, LOGBOOK_NOT_FOUND, "%s: no flight %s", lb->path, uid);
        if (insert_flight(lb, s, err) || flight_id_of(lb, s->uid, &id, err)) return -1;
    }
    return e ? update_flight(lb, id, e, err) : 0;
}

int logbook_flight_begin(logbook *lb, const logbook_start *s, logbook_error *err)
{
    if (lb_begin(lb, err)) return -1;
    if (insert_flight(lb, s, err) || lb_commit(lb, err)) {
        lb_rollback(lb);
        return -1;
    }
    return 0;
}

int logbook_flight_finish(logbook *lb, const logbook_end *e, logbook_error *err)
{
    if (lb_begin(lb, err)) return -1;
    if (lb_write_flight(lb, NULL, e, 0, err) || lb_commit(lb, err)) {
        lb_rollback(lb);
        return -1;
    }
    return 0;
}

int logbook_record_flight(logbook *lb, const logbook_start *s, const logbook_end *e, bool *skipped,
                          logbook_error *err)
{
    if (skipped) *skipped = false;
    if (lb_begin(lb, err)) return -1;
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db,
                           "SELECT 1 FROM flights WHERE uid = ?1 OR (?2 IS NOT NULL AND "
                           "recording_hash = ?2) LIMIT 1",
                           -1, &st, NULL) != SQLITE_OK) {
        lb_rollback(lb);
        return lb_fail_db(lb, err, "reading the flights");
    }
    lb_bind_text(st, 1, s->uid);
    lb_bind_text(st, 2, e ? e->recording_hash : NULL);
    const int rc = sqlite3_step(st);
    sqlite3_finalize(st);
    if (rc == SQLITE_ROW) {
        if (skipped) *skipped = true;
        lb_rollback(lb);
        return 0;
    }
    if (rc != SQLITE_DONE) {
        lb_fail_db(lb, err, "reading the flights");
        lb_rollback(lb);
        return -1;
    }
    logbook_end end = e ? *e : (logbook_end){.uid = s->uid, .recording_partial = -1};
    end.uid = s->uid;
    if (lb_write_flight(lb, s, &end, 1, err) || lb_commit(lb, err)) {
        lb_rollback(lb);
        return -1;
    }
    return 0;
}

/* ---- Reading ------------------------------------------------------------------------------- */

#define FLIGHT_COLUMNS                                                                             \
    "f.id, f.uid, f.state, f.started_utc, f.ended_utc, t.name, f.lesson, f.scenario, "             \
    "f.scenario_name, f.scenario_hash, f.helicopter, f.helicopter_hash, f.autorot_version, "       \
    "f.input_device, f.failure_mode, f.verdict, f.reason, f.grade, f.passed, f.recording, "        \
    "f.recording_hash, f.recording_partial, f.debrief, f.debrief_flare"
#define FLIGHT_TEXT_COLUMNS 24 /* the reals follow */

static void read_flight(const logbook *lb, sqlite3_stmt *st, logbook_flight *f)
{
    memset(f, 0, sizeof *f);
    f->id = sqlite3_column_int64(st, 0);
    lb_col_text(st, 1, f->uid, sizeof f->uid);
    lb_col_text(st, 2, f->state, sizeof f->state);
    lb_col_text(st, 3, f->started_utc, sizeof f->started_utc);
    lb_col_text(st, 4, f->ended_utc, sizeof f->ended_utc);
    lb_col_text(st, 5, f->trainee, sizeof f->trainee);
    lb_col_text(st, 6, f->lesson, sizeof f->lesson);
    lb_col_text(st, 7, f->scenario, sizeof f->scenario);
    lb_col_text(st, 8, f->scenario_name, sizeof f->scenario_name);
    lb_col_text(st, 9, f->scenario_hash, sizeof f->scenario_hash);
    lb_col_text(st, 10, f->helicopter, sizeof f->helicopter);
    lb_col_text(st, 11, f->helicopter_hash, sizeof f->helicopter_hash);
    lb_col_text(st, 12, f->autorot_version, sizeof f->autorot_version);
    lb_col_text(st, 13, f->input_device, sizeof f->input_device);
    lb_col_text(st, 14, f->failure_mode, sizeof f->failure_mode);
    lb_col_text(st, 15, f->verdict, sizeof f->verdict);
    lb_col_text(st, 16, f->reason, sizeof f->reason);
    lb_col_text(st, 17, f->grade, sizeof f->grade);
    f->passed = col_int_or(st, 18, -1);
    char rel[LOGBOOK_PATH_MAX];
    lb_col_text(st, 19, rel, sizeof rel);
    logbook_abs_path(lb, rel, f->recording, sizeof f->recording);
    lb_col_text(st, 20, f->recording_hash, sizeof f->recording_hash);
    f->recording_partial = col_int_or(st, 21, -1);
    lb_col_text(st, 22, rel, sizeof rel);
    logbook_abs_path(lb, rel, f->debrief, sizeof f->debrief);
    lb_col_text(st, 23, rel, sizeof rel);
    logbook_abs_path(lb, rel, f->debrief_flare, sizeof f->debrief_flare);
    for (int i = 0; i < N_REAL; i++)
        *(double *)((char *)f + real_columns[i].offset) = lb_col_real(st, FLIGHT_TEXT_COLUMNS + i);
}

/* "SELECT <columns> FROM flights f JOIN trainees t" with the reals. */
static void select_flights(char *sql, size_t size)
{
    int k = lb_snprintf(sql, size, "SELECT " FLIGHT_COLUMNS);
    for (int i = 0; i < N_REAL; i++)
        k += lb_snprintf(sql + k, size - (size_t)k, ", f.%s", real_columns[i].name);
    lb_snprintf(sql + k, size - (size_t)k,
                " FROM flights f JOIN trainees t ON t.id = f.trainee_id");
}

/* "YYYY-MM-DD" or an ISO 8601 UTC time into the stored form. */
static int since_of(const char *s, char *out, size_t size, logbook_error *err)
{
    int y, m, d, H = 0, M = 0, S = 0;
    char tail[8] = "";
    const size_t n = strlen(s);
    bool ok = false;
    if (n == 10)
        ok = sscanf(s, "%4d-%2d-%2d", &y, &m, &d) == 3;
    else if (n == 20)
        ok = sscanf(s, "%4d-%2d-%2dT%2d:%2d:%2d%1s", &y, &m, &d, &H, &M, &S, tail) == 7 &&
             !strcmp(tail, "Z");
    if (!ok || y < 1970 || y > 9999 || m < 1 || m > 12 || d < 1 || d > 31 || H > 23 || M > 59 ||
        S > 60 || H < 0 || M < 0 || S < 0)
        return lb_fail(err, LOGBOOK_BAD_VALUE,
                       "'%s' is not a date: YYYY-MM-DD or YYYY-MM-DDTHH:MM:SSZ (UTC)", s);
    lb_snprintf(out, size, "%04d-%02d-%02dT%02d:%02d:%02dZ", y, m, d, H, M, S);
    return 0;
}

int logbook_list(logbook *lb, const logbook_filter *f, logbook_flight **out, long *n,
                 logbook_error *err)
{
    *out = NULL;
    *n = 0;
    char since[32];
    if (f->since && since_of(f->since, since, sizeof since, err)) return -1;
    char sql[3000];
    select_flights(sql, sizeof sql);
    const size_t k = strlen(sql);
    lb_snprintf(
        sql + k, sizeof sql - k,
        " WHERE (?1 IS NULL OR t.name = ?1) AND (?2 IS NULL OR coalesce(f.lesson, '') = ?2) "
        "AND (?3 IS NULL OR f.started_utc >= ?3) ORDER BY f.started_utc DESC, f.id DESC "
        "LIMIT ?4");
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, sql, -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the flights");
    lb_bind_text(st, 1, f->trainee);
    lb_bind_text(st, 2, f->lesson);
    lb_bind_text(st, 3, f->since ? since : NULL);
    sqlite3_bind_int64(st, 4, f->last > 0 ? f->last : -1);
    long cap = 0;
    int rc;
    logbook_flight *v = NULL;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 64;
            logbook_flight *w = realloc(v, (size_t)cap * sizeof *v);
            if (!w) {
                free(v);
                sqlite3_finalize(st);
                return lb_fail(err, LOGBOOK_IO, "out of memory listing the flights");
            }
            v = w;
        }
        read_flight(lb, st, &v[(*n)++]);
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) {
        free(v);
        *n = 0;
        return lb_fail_db(lb, err, "reading the flights");
    }
    /* Newest first from the query; oldest first out. */
    for (long i = 0; i < *n / 2; i++) {
        logbook_flight t = v[i];
        v[i] = v[*n - 1 - i];
        v[*n - 1 - i] = t;
    }
    *out = v;
    return 0;
}

int logbook_get(logbook *lb, long long id, logbook_flight *out, char **summary, logbook_error *err)
{
    if (summary) *summary = NULL;
    char sql[3000];
    select_flights(sql, sizeof sql);
    lb_snprintf(sql + strlen(sql), sizeof sql - strlen(sql), " WHERE f.id = ?1");
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, sql, -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the flight");
    sqlite3_bind_int64(st, 1, id);
    int rc = sqlite3_step(st);
    if (rc == SQLITE_ROW) read_flight(lb, st, out);
    sqlite3_finalize(st);
    if (rc == SQLITE_DONE)
        return lb_fail(err, LOGBOOK_NOT_FOUND, "%s has no flight %lld", lb->path, id);
    if (rc != SQLITE_ROW) return lb_fail_db(lb, err, "reading the flight");
    if (!summary) return 0;
    if (sqlite3_prepare_v2(lb->db, "SELECT json FROM summaries WHERE flight_id = ?1", -1, &st,
                           NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the flight");
    sqlite3_bind_int64(st, 1, id);
    rc = sqlite3_step(st);
    const unsigned char *t = rc == SQLITE_ROW ? sqlite3_column_text(st, 0) : NULL;
    if (t) *summary = strdup((const char *)t);
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) return lb_fail_db(lb, err, "reading the flight");
    return 0;
}

int logbook_grades(logbook *lb, long long flight_id, logbook_grade **out, int *n,
                   logbook_error *err)
{
    *out = NULL;
    *n = 0;
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db,
                           "SELECT ordinal, standard, measure, measured, tolerance, low, high, "
                           "unit, met FROM grades WHERE flight_id = ?1 ORDER BY ordinal",
                           -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the grades");
    sqlite3_bind_int64(st, 1, flight_id);
    int cap = 0, rc;
    logbook_grade *v = NULL;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        if (*n == cap) {
            cap = cap ? 2 * cap : 16;
            logbook_grade *w = realloc(v, (size_t)cap * sizeof *v);
            if (!w) break;
            v = w;
        }
        logbook_grade *g = &v[(*n)++];
        g->ordinal = sqlite3_column_int(st, 0);
        lb_col_text(st, 1, g->standard, sizeof g->standard);
        lb_col_text(st, 2, g->measure, sizeof g->measure);
        g->measured = lb_col_real(st, 3);
        lb_col_text(st, 4, g->tolerance, sizeof g->tolerance);
        g->low = lb_col_real(st, 5);
        g->high = lb_col_real(st, 6);
        lb_col_text(st, 7, g->unit, sizeof g->unit);
        g->met = sqlite3_column_int(st, 8);
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) {
        free(v);
        *out = NULL;
        *n = 0;
        return lb_fail_db(lb, err, "reading the grades");
    }
    *out = v;
    return 0;
}

/* ---- Progress ------------------------------------------------------------------------------ */

static long long trainee_of(logbook *lb, const char *name, logbook_error *err)
{
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db, "SELECT id FROM trainees WHERE name = ?1", -1, &st, NULL) !=
        SQLITE_OK) {
        lb_fail_db(lb, err, "reading the trainees");
        return -2;
    }
    lb_bind_text(st, 1, name);
    const int rc = sqlite3_step(st);
    const long long id = rc == SQLITE_ROW ? sqlite3_column_int64(st, 0) : -1;
    sqlite3_finalize(st);
    if (rc != SQLITE_ROW && rc != SQLITE_DONE) {
        lb_fail_db(lb, err, "reading the trainees");
        return -2;
    }
    if (id < 0) lb_fail(err, LOGBOOK_NOT_FOUND, "%s has no trainee '%s'", lb->path, name);
    return id;
}

static int lesson_index(logbook_progress *p, const char *lesson)
{
    for (int i = 0; i < p->n_lessons; i++)
        if (!strcmp(p->lessons[i].lesson, lesson)) return i;
    logbook_lesson_progress *v =
        realloc(p->lessons, (size_t)(p->n_lessons + 1) * sizeof *p->lessons);
    if (!v) return -1;
    p->lessons = v;
    logbook_lesson_progress *l = &v[p->n_lessons];
    memset(l, 0, sizeof *l);
    lb_snprintf(l->lesson, sizeof l->lesson, "%s", lesson);
    l->best_flight_id = l->last_flight_id = -1;
    return p->n_lessons++;
}

int logbook_progress_get(logbook *lb, const char *trainee, logbook_progress *out,
                         logbook_error *err)
{
    memset(out, 0, sizeof *out);
    for (int m = 0; m < LOGBOOK_MEASURES; m++) out->band_low[m] = out->band_high[m] = NAN;
    lb_snprintf(out->trainee, sizeof out->trainee, "%s", trainee);
    const long long tid = trainee_of(lb, trainee, err);
    if (tid < 0) return -1;
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(
            lb->db,
            "SELECT id, coalesce(lesson, ''), started_utc, coalesce(verdict, ''), entry_delay_s, "
            "rotor_min_percent, flare_start_difference_ft, touchdown_w_fps, grade, passed, "
            "grade_value, (SELECT count(*) FROM grades g WHERE g.flight_id = f.id), "
            "(SELECT count(*) FROM grades g WHERE g.flight_id = f.id AND g.met) "
            "FROM flights f WHERE trainee_id = ?1 AND state != 'flying' "
            "ORDER BY started_utc, id",
            -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the progress");
    sqlite3_bind_int64(st, 1, tid);
    long cap = 0;
    int rc;
    /* The best grade so far per lesson: passed first, then the grade's number, then newer. */
    double *best_value = NULL;
    int *best_passed = NULL;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        if (out->n_points == cap) {
            cap = cap ? 2 * cap : 256;
            logbook_progress_point *w = realloc(out->points, (size_t)cap * sizeof *w);
            if (!w) break;
            out->points = w;
        }
        logbook_progress_point *pt = &out->points[out->n_points++];
        pt->flight_id = sqlite3_column_int64(st, 0);
        pt->attempt = (int)out->n_points;
        lb_col_text(st, 1, pt->lesson, sizeof pt->lesson);
        lb_col_text(st, 2, pt->started_utc, sizeof pt->started_utc);
        lb_col_text(st, 3, pt->verdict, sizeof pt->verdict);
        for (int m = 0; m < LOGBOOK_MEASURES; m++) pt->value[m] = lb_col_real(st, 4 + m);
        const int li = lesson_index(out, pt->lesson);
        if (li < 0) break;
        if (li >= 0) {
            int *bp = realloc(best_passed, (size_t)out->n_lessons * sizeof *bp);
            if (bp) best_passed = bp;
            double *bv = realloc(best_value, (size_t)out->n_lessons * sizeof *bv);
            if (bv) best_value = bv;
            if (!bp || !bv) break;
            if (out->lessons[li].attempts == 0) {
                best_passed[li] = -2;
                best_value[li] = -INFINITY;
            }
        }
        logbook_lesson_progress *l = &out->lessons[li];
        char grade[32];
        lb_col_text(st, 8, grade, sizeof grade);
        const int passed = col_int_or(st, 9, -1);
        double gv = lb_col_real(st, 10);
        const int standards = sqlite3_column_int(st, 11), met = sqlite3_column_int(st, 12);
        l->attempts++;
        l->passed += passed == 1;
        l->last_flight_id = pt->flight_id;
        lb_snprintf(l->last_utc, sizeof l->last_utc, "%s", pt->started_utc);
        if (grade[0] || standards) {
            lb_snprintf(l->last_grade, sizeof l->last_grade, "%s", grade);
            l->last_met = met;
            l->last_standards = standards;
            if (isnan(gv)) gv = -INFINITY;
            const int p1 = passed == 1;
            if (p1 > best_passed[li] || (p1 == best_passed[li] && gv >= best_value[li])) {
                best_passed[li] = p1;
                best_value[li] = gv;
                lb_snprintf(l->best_grade, sizeof l->best_grade, "%s", grade);
                l->best_flight_id = pt->flight_id;
            }
        }
    }
    sqlite3_finalize(st);
    free(best_passed);
    free(best_value);
    if (rc != SQLITE_DONE) {
        logbook_progress_free(out);
        return rc == SQLITE_ROW ? lb_fail(err, LOGBOOK_IO, "out of memory reading the progress")
                                : lb_fail_db(lb, err, "reading the progress");
    }
    /* Each measure's band: its newest standard's. */
    if (sqlite3_prepare_v2(lb->db,
                           "SELECT g.low, g.high, g.standard FROM grades g JOIN flights f ON "
                           "f.id = g.flight_id WHERE g.key_measure = ?1 AND f.trainee_id = ?2 "
                           "ORDER BY f.started_utc DESC, f.id DESC LIMIT 1",
                           -1, &st, NULL) != SQLITE_OK) {
        logbook_progress_free(out);
        return lb_fail_db(lb, err, "reading the progress");
    }
    for (int m = 0; m < LOGBOOK_MEASURES; m++) {
        sqlite3_reset(st);
        sqlite3_bind_int(st, 1, m);
        sqlite3_bind_int64(st, 2, tid);
        rc = sqlite3_step(st);
        if (rc == SQLITE_ROW) {
            out->band_low[m] = lb_col_real(st, 0);
            out->band_high[m] = lb_col_real(st, 1);
            lb_col_text(st, 2, out->band_standard[m], sizeof out->band_standard[m]);
        } else if (rc != SQLITE_DONE) {
            sqlite3_finalize(st);
            logbook_progress_free(out);
            return lb_fail_db(lb, err, "reading the progress");
        }
    }
    sqlite3_finalize(st);
    return 0;
}

void logbook_progress_free(logbook_progress *p)
{
    free(p->lessons);
    free(p->points);
    p->lessons = NULL;
    p->points = NULL;
    p->n_lessons = 0;
    p->n_points = 0;
}

int logbook_best_grades(logbook *lb, const char *trainee, logbook_lesson_best **out, int *n,
                        logbook_error *err)
{
    *out = NULL;
    *n = 0;
    const long long tid = trainee_of(lb, trainee, err);
    if (tid == -1) return 0; /* a trainee who has not flown: no grades */
    if (tid < 0) return -1;
    sqlite3_stmt *st;
    if (sqlite3_prepare_v2(lb->db,
                           "SELECT lesson, grade, passed, id, started_utc FROM flights "
                           "WHERE trainee_id = ?1 AND lesson IS NOT NULL AND lesson != '' AND "
                           "state = 'done' ORDER BY lesson, (grade IS NOT NULL OR passed IS NOT "
                           "NULL) DESC, coalesce(passed, 0) DESC, grade_value DESC NULLS LAST, "
                           "started_utc DESC, id DESC",
                           -1, &st, NULL) != SQLITE_OK)
        return lb_fail_db(lb, err, "reading the grades");
    sqlite3_bind_int64(st, 1, tid);
    int cap = 0, rc;
    logbook_lesson_best *v = NULL;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        char lesson[LOGBOOK_TEXT_MAX];
        lb_col_text(st, 0, lesson, sizeof lesson);
        if (*n > 0 && !strcmp(v[*n - 1].lesson, lesson)) {
            v[*n - 1].attempts++;
            continue;
        }
        if (*n == cap) {
            cap = cap ? 2 * cap : 16;
            logbook_lesson_best *w = realloc(v, (size_t)cap * sizeof *v);
            if (!w) break;
            v = w;
        }
        logbook_lesson_best *b = &v[(*n)++];
        memset(b, 0, sizeof *b);
        lb_snprintf(b->lesson, sizeof b->lesson, "%s", lesson);
        lb_col_text(st, 1, b->grade, sizeof b->grade);
        b->passed = col_int_or(st, 2, -1);
        b->flight_id = sqlite3_column_int64(st, 3);
        lb_col_text(st, 4, b->started_utc, sizeof b->started_utc);
        b->attempts = 1;
    }
    sqlite3_finalize(st);
    if (rc != SQLITE_DONE) {
        free(v);
        *n = 0;
        return rc == SQLITE_ROW ? lb_fail(err, LOGBOOK_IO, "out of memory reading the grades")
                                : lb_fail_db(lb, err, "reading the grades");
    }
    *out = v;
    return 0;
}

int logbook_best_grades_at(const char *path, const char *trainee, char *trainee_out,
                           size_t trainee_size, logbook_lesson_best **out, int *n,
                           logbook_error *err)
{
    *out = NULL;
    *n = 0;
    char file[LOGBOOK_PATH_MAX], who[LOGBOOK_TEXT_MAX] = "";
    if (path)
        lb_snprintf(file, sizeof file, "%s", path);
    else if (logbook_default_path(file, sizeof file, err))
        return -1;
    logbook_def d;
    logbook_def_default(&d);
    d.path = file;
    d.create = false;
    logbook *lb = logbook_open(&d, err);
    if (!lb) {
        if (err->status != LOGBOOK_NOT_FOUND) return -1;
        if (trainee_out) lb_snprintf(trainee_out, trainee_size, "%s", trainee ? trainee : "");
        return 0; /* no logbook yet */
    }
    int rc = 0;
    if (trainee)
        lb_snprintf(who, sizeof who, "%s", trainee);
    else
        rc = logbook_default_trainee(lb, who, sizeof who, err);
    if (rc == 0) rc = logbook_best_grades(lb, who, out, n, err);
    if (trainee_out) lb_snprintf(trainee_out, trainee_size, "%s", who);
    logbook_close(lb);
    return rc;
}
