/* logbook_internal.h: the logbook room's own parts (private: logbook/ and its white-box tests):
 * the handle, the schema and its migrations, the recovery of interrupted flights, and the
 * helpers the room's files share. */
#ifndef AUTOROT_LOGBOOK_INTERNAL_H
#define AUTOROT_LOGBOOK_INTERNAL_H

#include <sqlite3.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>

#include "logbook/logbook.h"

struct logbook {
    sqlite3 *db;
    char path[LOGBOOK_PATH_MAX];
    char dir[LOGBOOK_PATH_MAX];     /* the folder of the file */
    char base[LOGBOOK_TEXT_MAX];    /* the file's name */
    char rec_dir[LOGBOOK_PATH_MAX]; /* DIR/recordings */
    char fig_dir[LOGBOOK_PATH_MAX]; /* DIR/figures */
    int opened_version;
    int recovered;
};

/* snprintf that cuts a too-long result short (paths are bounded by LOGBOOK_PATH_MAX; a longer
 * one fails later where it is used). Returns what snprintf returns. */
int lb_snprintf(char *out, size_t size, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* err = status and a printf message; returns -1. */
int lb_fail(logbook_error *err, logbook_status st, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* err from SQLite's last error on lb's connection, with what was being done. Returns -1. */
int lb_fail_db(logbook *lb, logbook_error *err, const char *what);
/* The status an SQLite result code means: corrupt or not a database -> REFUSED, else IO. */
logbook_status lb_status_of(int rc);

/* Runs SQL (no result rows). Returns 0, or -1 with err. */
int lb_exec(logbook *lb, const char *sql, logbook_error *err);
/* BEGIN IMMEDIATE (the write lock, waiting up to the busy timeout), COMMIT, ROLLBACK. */
int lb_begin(logbook *lb, logbook_error *err);
int lb_commit(logbook *lb, logbook_error *err);
void lb_rollback(logbook *lb);

/* The schema: creates version 1 in a new file and migrates to LOGBOOK_SCHEMA_VERSION, one
 * transaction per version (each re-reads user_version under the write lock, so that two
 * processes opening one old file migrate it once). Returns 0, or -1 with err. */
int lb_schema_upgrade(logbook *lb, int from_version, logbook_error *err);
/* The version-1 tables (for the migration test and new files). */
extern const char lb_schema_v1_sql[];

/* The interrupted flights of dead processes (logbook.h). Returns 0, or -1 with err. */
int lb_recover(logbook *lb, logbook_error *err);

/* FNV-1a 64 of a file's bytes into hex (17 bytes). Returns 0, or -1 with errno set. */
int lb_hash_file(const char *path, char hex[17]);
/* Copies a file (atomically). Returns 0, or -1 with err. */
int lb_copy_file(const char *from, const char *to, logbook_error *err);
/* The folder, the file's name and the recordings folder of a logbook file's path. */
void lb_split_path(const char *file, char *dir, size_t dir_size, char *base, size_t base_size,
                   char *rec_dir, size_t rec_size);
/* mkdir -p. Returns 0, or -1 with errno. */
int lb_mkdirs(const char *path);
/* The path rel to the logbook's folder when it lies inside it, else path itself. */
void lb_rel_path(const logbook *lb, const char *path, char *out, size_t size);

/* The band a grader's tolerance (JSON text) allows: a number is an upper limit, [lo, hi] or an
 * object with min/max (low/high, lower/upper, or target and plus_minus) a band; NaN for an open
 * end. Returns 0, or -1 when it says nothing usable (both NaN). */
int lb_tolerance_band(const char *tolerance_json, double *low, double *high);

/* Binds text or null. */
int lb_bind_text(sqlite3_stmt *st, int i, const char *s);
/* Binds a finite double or null. */
int lb_bind_real(sqlite3_stmt *st, int i, double v);
/* A column as text into out ("" for null). */
void lb_col_text(sqlite3_stmt *st, int i, char *out, size_t size);
/* A column as a double (NaN for null). */
double lb_col_real(sqlite3_stmt *st, int i);

/* Completes or inserts a flight inside an open transaction (logbook.c). mode: 0 finish an
 * existing row, 1 insert a whole new one, 2 finish and insert it if missing (the writer). */
int lb_write_flight(logbook *lb, const logbook_start *s, const logbook_end *e, int mode,
                    logbook_error *err);
/* The trainee's id, created if new; last_used_utc set to now when touch. */
int lb_trainee_id(logbook *lb, const char *name, bool touch, long long *id, logbook_error *err);

#endif
